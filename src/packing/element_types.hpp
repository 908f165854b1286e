#pragma once
// The element types of a generated bed: packing.fractions turned into one
// type per disc.
#include <cstdint>
#include <vector>

#include "scenario/scenario.hpp"

namespace soilbin {

// `count` types in the exact proportions of packing.fractions (rounded), in a
// random order drawn from `seed`.
std::vector<std::uint8_t> shuffled_types(const PackingSettings& packing, std::size_t count, std::uint64_t seed);

// The mean disc area of the mix, m^2: sum over types of fraction x pi r^2.
double mean_disc_area_m2(const PackingSettings& packing);

}  // namespace soilbin
