#pragma once
// The disc pairs that may touch: a grid of cells one largest diameter wide,
// where two discs closer than the sum of their radii lie in the same or
// neighbouring cells. Found anew at each call (the plain engine's search; the
// bed's preparation uses it to bond and to watch overlaps).
#include <cstdint>
#include <vector>

#include "state/world.hpp"

namespace soilbin {

// A disc pair (i, j) as one number, i in the high half: ordered as (i, j).
inline std::uint64_t pair_key(std::int32_t i, std::int32_t j) {
    return static_cast<std::uint64_t>(i) << 32 | static_cast<std::uint32_t>(j);
}
inline std::int32_t first_of(std::uint64_t key) { return static_cast<std::int32_t>(key >> 32); }
inline std::int32_t second_of(std::uint64_t key) { return static_cast<std::int32_t>(key & 0xffffffffu); }

// For each disc i, the discs j > i in its cell and the eight around it, in
// ascending order (a disc with a position that is not finite has none).
std::vector<std::vector<std::int32_t>> close_pairs_above(const Discs& discs);

// The largest overlap r_i + r_j - |x_j - x_i| of any disc pair, m (0 when none overlaps).
double max_overlap_m(const Discs& discs);

// The special cycle (section 2.3): joins every pair that overlaps by more
// than min_overlap_m (>= 0: such pairs touch) and is not bonded yet, in
// ascending (i, j) order, each bond keeping the tangential spring its
// contact holds in `springs` (an engine's Engine::pair_springs(): a bed
// bonded at rest stays at rest). Returns the number of bonds installed.
struct PairSpring {  // the tangential spring e_s of the disc pair (i, j), i < j
    std::int32_t i = 0, j = 0;
    double es_N = 0.0;
};
std::size_t install_bonds(World& world, const std::vector<PairSpring>& springs, double min_overlap_m = 0.0);

}  // namespace soilbin
