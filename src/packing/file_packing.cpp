#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include <libfccp/csv.h>

#include "packing/packing.hpp"
#include "scenario/load_scenario.hpp"

namespace soilbin {

namespace {

// A packing file's discs may touch with a small overlap (the special cycle
// bonds touching pairs), not lie inside each other: 10 % of the smaller
// radius (0.35 mm for Table 2's 7 mm discs) loads k_np with 300 N, over a
// thousand times a disc's weight, and shoots the pair apart at the first step.
constexpr double kMaxOverlapShare = 0.10;

// The first disc (in file order) that leaves the bin or overlaps another by
// more than kMaxOverlapShare of the smaller radius, with the largest such
// overlap; a cell grid of the largest diameter finds the pairs.
void check_placement(const Discs& d, const std::vector<std::size_t>& lines, const Scenario& s,
                     const std::string& path) {
    const double half_width = 0.5 * s.bin.width_m, floor_y = -s.bin.depth_m;
    for (std::size_t k = 0; k < d.size(); ++k) {
        const bool out =
            d.x_m[k] - d.r_m[k] < -half_width || d.x_m[k] + d.r_m[k] > half_width || d.y_m[k] - d.r_m[k] < floor_y;
        if (out)
            throw ScenarioError({path + ":" + std::to_string(lines[k]) + ": disc " + std::to_string(k) + " at (" +
                                 std::to_string(d.x_m[k]) + ", " + std::to_string(d.y_m[k]) +
                                 ") m, r = " + std::to_string(d.r_m[k]) + " m, lies outside the bin (x within +-" +
                                 std::to_string(half_width) + " m, y above the floor at " + std::to_string(floor_y) +
                                 " m)"});
    }
    double cell_m = 0.0;
    for (const double r : d.r_m) cell_m = std::max(cell_m, 2.0 * r);
    std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
    const auto cell_of = [&](double x, double y) {
        return std::pair{static_cast<std::int64_t>(std::floor(x / cell_m)),
                         static_cast<std::int64_t>(std::floor(y / cell_m))};
    };
    const auto key = [](std::int64_t cx, std::int64_t cy) { return cx * 2654435761LL + cy; };
    for (std::size_t k = 0; k < d.size(); ++k) {
        const auto [cx, cy] = cell_of(d.x_m[k], d.y_m[k]);
        cells[key(cx, cy)].push_back(k);
    }
    std::size_t first = d.size(), partner = 0;
    double largest_m = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k) {
        const auto [cx, cy] = cell_of(d.x_m[k], d.y_m[k]);
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy) {
                const auto it = cells.find(key(cx + dx, cy + dy));
                if (it == cells.end()) continue;
                for (const std::size_t j : it->second) {
                    if (j <= k) continue;
                    const double overlap = d.r_m[k] + d.r_m[j] - std::hypot(d.x_m[k] - d.x_m[j], d.y_m[k] - d.y_m[j]);
                    if (overlap <= kMaxOverlapShare * std::min(d.r_m[k], d.r_m[j])) continue;
                    if (k < first) first = k, partner = j;
                    largest_m = std::max(largest_m, overlap);
                }
            }
    }
    if (first < d.size())
        throw ScenarioError({path + ":" + std::to_string(lines[first]) + ": disc " + std::to_string(first) +
                             " overlaps disc " + std::to_string(partner) + " (line " + std::to_string(lines[partner]) +
                             ") by more than 10 % of the smaller radius; the largest overlap in the file is " +
                             std::to_string(largest_m * 1e3) +
                             " mm. Discs may touch (a small overlap bonds them), not lie inside each other"});
}

}  // namespace

Discs file_packing(const Scenario& s) {
    const std::string path = s.packing.file.string();
    Discs discs;
    std::vector<std::size_t> lines;  // each disc's line in the file, for messages
    try {
        io::CSVReader<7, io::trim_chars<' ', '\t'>, io::no_quote_escape<','>, io::throw_on_overflow,
                      io::single_and_empty_line_comment<'#'>>
            in(path);
        in.read_header(io::ignore_extra_column | io::ignore_missing_column, "x_m", "y_m", "r_m", "vx_m_per_s",
                       "vy_m_per_s", "w_rad_per_s", "prescribed");
        for (const char* column : {"x_m", "y_m", "r_m"})
            if (!in.has_column(column))
                throw ScenarioError({path + ": the packing file has no column '" + column + "'"});
        double x = 0, y = 0, r = 0, vx = 0, vy = 0, w = 0;
        int prescribed = 0;
        while (in.read_row(x, y, r, vx, vy, w, prescribed)) {
            int type = -1;
            for (std::size_t t = 0; t < s.packing.diameters_m.size(); ++t)
                if (std::fabs(2.0 * r - s.packing.diameters_m[t]) < 2e-9) type = static_cast<int>(t);
            if (type < 0)
                throw ScenarioError({path + ":" + std::to_string(in.get_file_line()) + ": r_m = " + std::to_string(r) +
                                     " m is not half of any packing.diameters_m"});
            discs.add({x, y}, r, s.packing.masses_kg[type], static_cast<std::uint8_t>(type));
            lines.push_back(in.get_file_line());
            discs.vx_m_per_s.back() = vx;
            discs.vy_m_per_s.back() = vy;
            discs.w_rad_per_s.back() = w;
            discs.prescribed.back() = prescribed != 0 ? 1 : 0;
            vx = vy = w = 0.0;
            prescribed = 0;
        }
    } catch (const io::error::base& e) {
        throw ScenarioError({std::string("packing file: ") + e.what()});
    }
    if (discs.size() == 0) throw ScenarioError({path + ": packing file holds no discs"});
    check_placement(discs, lines, s, path);
    return discs;
}

}  // namespace soilbin
