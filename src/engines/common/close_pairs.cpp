#include "engines/common/close_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace soilbin {

std::vector<std::vector<std::int32_t>> close_pairs_above(const Discs& d) {
    const std::size_t n = d.size();
    double largest_r = 0.0;
    for (const double r : d.r_m) largest_r = std::max(largest_r, r);
    const double cell = largest_r > 0.0 ? 2.0 * largest_r : 1.0;
    auto cell_of = [&](std::size_t k) {
        return std::pair<std::int64_t, std::int64_t>{static_cast<std::int64_t>(std::floor(d.x_m[k] / cell)),
                                                     static_cast<std::int64_t>(std::floor(d.y_m[k] / cell))};
    };
    auto cell_key = [](std::int64_t cx, std::int64_t cy) {
        return static_cast<std::uint64_t>(cx + (std::int64_t{1} << 31)) << 32 |
               static_cast<std::uint32_t>(cy + (std::int64_t{1} << 31));
    };
    std::unordered_map<std::uint64_t, std::vector<std::int32_t>> cells;
    std::vector<bool> placed(n, false);
    for (std::size_t k = 0; k < n; ++k) {
        if (!std::isfinite(d.x_m[k]) || !std::isfinite(d.y_m[k])) continue;  // lost: touches nothing
        const auto [cx, cy] = cell_of(k);
        cells[cell_key(cx, cy)].push_back(static_cast<std::int32_t>(k));
        placed[k] = true;
    }
    std::vector<std::vector<std::int32_t>> above(n);
    for (std::size_t k = 0; k < n; ++k) {
        if (!placed[k]) continue;
        const auto [cx, cy] = cell_of(k);
        for (std::int64_t y = cy - 1; y <= cy + 1; ++y)
            for (std::int64_t x = cx - 1; x <= cx + 1; ++x) {
                const auto found = cells.find(cell_key(x, y));
                if (found == cells.end()) continue;
                for (const std::int32_t j : found->second)
                    if (static_cast<std::size_t>(j) > k) above[k].push_back(j);
            }
        std::sort(above[k].begin(), above[k].end());
    }
    return above;
}

double max_overlap_m(const Discs& d) {
    double worst = 0.0;
    const std::vector<std::vector<std::int32_t>> above = close_pairs_above(d);
    for (std::size_t i = 0; i < d.size(); ++i)
        for (const std::int32_t j : above[i]) {
            const double dist = length(d.position(static_cast<std::size_t>(j)) - d.position(i));
            worst = std::max(worst, d.r_m[i] + d.r_m[static_cast<std::size_t>(j)] - dist);
        }
    return worst;
}

std::size_t install_bonds(World& world, const std::vector<PairSpring>& springs, double min_overlap_m) {
    const Discs& d = world.discs;
    std::unordered_map<std::uint64_t, double> spring_of;
    for (const PairSpring& s : springs) spring_of[pair_key(s.i, s.j)] = s.es_N;
    std::unordered_set<std::uint64_t> bonded;
    for (std::size_t b = 0; b < world.bonds.size(); ++b) {
        const auto bond = static_cast<std::int32_t>(b);
        bonded.insert(pair_key(world.bonds.first(bond), world.bonds.second(bond)));
    }
    std::size_t installed = 0;
    const std::vector<std::vector<std::int32_t>> above = close_pairs_above(d);
    for (std::size_t a = 0; a < d.size(); ++a) {
        const auto i = static_cast<std::int32_t>(a);
        for (const std::int32_t j : above[a]) {
            const std::uint64_t key = pair_key(i, j);
            if (bonded.count(key)) continue;
            const double dist = length(d.position(static_cast<std::size_t>(j)) - d.position(a));
            if (!(d.r_m[a] + d.r_m[static_cast<std::size_t>(j)] - dist > min_overlap_m)) continue;
            const auto spring = spring_of.find(key);
            world.bonds.install(i, j, spring == spring_of.end() ? 0.0 : spring->second);
            ++installed;
        }
    }
    return installed;
}

}  // namespace soilbin
