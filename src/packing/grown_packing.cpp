#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "packing/element_types.hpp"
#include "packing/packing.hpp"
#include "packing/split_mix.hpp"

namespace soilbin {

namespace {

// A uniform grid of cells one largest start diameter wide, each holding the
// discs whose centre lies in it: a new disc need only be tested against the
// 3 x 3 cells around its own.
class PlacementGrid {
public:
    PlacementGrid(double x_lo, double y_lo, double width_m, double height_m, double cell_m)
        : x_lo_(x_lo),
          y_lo_(y_lo),
          cell_m_(cell_m),
          columns_(static_cast<int>(std::ceil(width_m / cell_m)) + 1),
          rows_(static_cast<int>(std::ceil(height_m / cell_m)) + 1),
          cells_(static_cast<std::size_t>(columns_) * rows_) {}

    bool free(const Discs& d, Vec2 c, double r) const {
        const int cx = column(c.x), cy = row(c.y);
        for (int y = std::max(0, cy - 1); y <= std::min(rows_ - 1, cy + 1); ++y)
            for (int x = std::max(0, cx - 1); x <= std::min(columns_ - 1, cx + 1); ++x)
                for (const std::size_t k : cells_[static_cast<std::size_t>(y) * columns_ + x]) {
                    const double dx = d.x_m[k] - c.x, dy = d.y_m[k] - c.y, reach = d.r_m[k] + r;
                    if (dx * dx + dy * dy < reach * reach) return false;
                }
        return true;
    }
    void add(Vec2 c, std::size_t k) {
        cells_[static_cast<std::size_t>(row(c.y)) * columns_ + column(c.x)].push_back(k);
    }

private:
    int column(double x) const { return std::clamp(static_cast<int>((x - x_lo_) / cell_m_), 0, columns_ - 1); }
    int row(double y) const { return std::clamp(static_cast<int>((y - y_lo_) / cell_m_), 0, rows_ - 1); }
    double x_lo_, y_lo_, cell_m_;
    int columns_, rows_;
    std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace

std::size_t grown_disc_count(const Scenario& s) {
    const PackingSettings& p = s.packing;
    return static_cast<std::size_t>(
        std::llround(p.solid_fraction * s.bin.width_m * p.fill_height_m / mean_disc_area_m2(p)));
}

Discs grown_start(const Scenario& s) {
    const PackingSettings& p = s.packing;
    const std::size_t count = grown_disc_count(s);
    // The larger discs first: placed at random they would find no room late
    // in the sequence, and the order of the bed's numbering is set afterwards.
    std::vector<std::uint8_t> types = shuffled_types(p, count, s.run.seed);
    std::stable_sort(types.begin(), types.end(),
                     [&](std::uint8_t a, std::uint8_t b) { return p.diameters_m[a] > p.diameters_m[b]; });
    const double ratio = p.grow_start_ratio;
    const double d_max = *std::max_element(p.diameters_m.begin(), p.diameters_m.end());
    const double x_lo = -0.5 * s.bin.width_m, y_lo = -s.bin.depth_m;
    PlacementGrid grid(x_lo, y_lo, s.bin.width_m, p.fill_height_m, ratio * d_max);
    SplitMix64 rng(s.run.seed ^ 0x6772'6f77'6e00'0000ULL);  // "grown": not the types' stream
    Discs discs;
    constexpr int kAttemptsPerDisc = 100000;
    for (const std::uint8_t type : types) {
        const double r = ratio * 0.5 * p.diameters_m[type];
        bool placed = false;
        for (int attempt = 0; attempt < kAttemptsPerDisc && !placed; ++attempt) {
            const Vec2 c{x_lo + r + rng.uniform() * (s.bin.width_m - 2.0 * r),
                         y_lo + r + rng.uniform() * (p.fill_height_m - 2.0 * r)};
            if (!grid.free(discs, c, r)) continue;
            grid.add(c, discs.size());
            discs.add(c, r, p.masses_kg[type], type);
            placed = true;
        }
        if (!placed)
            throw std::runtime_error("packing: no room for disc " + std::to_string(discs.size() + 1) + " of " +
                                     std::to_string(count) +
                                     " at the start of growth; lower packing.solid_fraction or "
                                     "packing.grow_start_ratio");
    }
    return discs;
}

}  // namespace soilbin
