#include <algorithm>
#include <cmath>

#include "packing/packing.hpp"
#include "packing/split_mix.hpp"

namespace soilbin {

namespace {

// Type of the next disc, drawn independently with the number fractions.
std::uint8_t draw_type(const PackingSettings& p, SplitMix64& rng) {
    const double u = rng.uniform();
    double cumulative = 0.0;
    for (std::size_t t = 0; t + 1 < p.fractions.size(); ++t) {
        cumulative += p.fractions[t];
        if (u < cumulative) return static_cast<std::uint8_t>(t);
    }
    return static_cast<std::uint8_t>(p.fractions.size() - 1);
}

}  // namespace

Discs rows_packing(const Scenario& s) {
    const PackingSettings& p = s.packing;
    const double d_max = *std::max_element(p.diameters_m.begin(), p.diameters_m.end());
    const double half_width = 0.5 * s.bin.width_m;
    const double y_floor = -s.bin.depth_m;
    SplitMix64 rng(s.run.seed);
    Discs discs;
    // Rows one largest diameter apart cannot overlap whatever the mix; each row
    // starts at a random offset so that the rows above do not stack into columns.
    for (double y = y_floor + 0.5 * d_max; y + 0.5 * d_max <= y_floor + p.fill_height_m; y += d_max) {
        double x_left_edge = -half_width + rng.uniform() * 0.5 * d_max;
        std::uint8_t type = draw_type(p, rng);
        while (x_left_edge + p.diameters_m[type] <= half_width) {
            const double r = 0.5 * p.diameters_m[type];
            discs.add({x_left_edge + r, y}, r, p.masses_kg[type], type);
            x_left_edge += 2.0 * r;  // the next disc touches this one
            type = draw_type(p, rng);
        }
    }
    return discs;
}

}  // namespace soilbin
