#include "packing/element_types.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "packing/split_mix.hpp"

namespace soilbin {

std::vector<std::uint8_t> shuffled_types(const PackingSettings& p, std::size_t count, std::uint64_t seed) {
    std::vector<std::uint8_t> types;
    types.reserve(count);
    double cumulative = 0.0;
    for (std::size_t t = 0; t < p.fractions.size(); ++t) {
        cumulative += p.fractions[t];
        const auto until =
            t + 1 == p.fractions.size() ? count : static_cast<std::size_t>(std::llround(cumulative * count));
        while (types.size() < std::min(until, count)) types.push_back(static_cast<std::uint8_t>(t));
    }
    SplitMix64 rng(seed);
    for (std::size_t k = types.size(); k > 1; --k) std::swap(types[k - 1], types[rng.below(k)]);
    return types;
}

double mean_disc_area_m2(const PackingSettings& p) {
    double area = 0.0;
    for (std::size_t t = 0; t < p.fractions.size(); ++t)
        area += p.fractions[t] * std::numbers::pi * 0.25 * p.diameters_m[t] * p.diameters_m[t];
    return area;
}

}  // namespace soilbin
