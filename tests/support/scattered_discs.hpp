#pragma once
// Discs strewn at random (a fixed seed) over a width_m x height_m box, the
// paper's two sizes (8 and 7 mm) half and half, for the tests that need a
// bed without settling one.
#include <cstdint>

#include "state/world.hpp"

namespace soilbin::testing {

inline Discs scattered_discs(int n, std::uint64_t seed, double width_m, double height_m) {
    Discs d;
    std::uint64_t state = seed;
    auto uniform = [&state] {  // a 64-bit LCG's top 53 bits, in [0, 1)
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) * 0x1.0p-53;
    };
    for (int k = 0; k < n; ++k)
        d.add({width_m * uniform(), height_m * uniform()}, uniform() < 0.5 ? 0.004 : 0.0035, 0.02, 0);
    return d;
}

}  // namespace soilbin::testing
