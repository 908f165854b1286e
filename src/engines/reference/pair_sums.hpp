#pragma once
// The load sums of one block of discs, each disc summing its own pairs from
// what the law left in its thread's PairRing, in the order PairIncidence
// gives: each pair's bonds::add_pair_side (bonds/pair_side_load.hpp), so the
// bits are those of the plain engine's loop. Eight discs run side by side
// where the kernels are built with AVX-512 (SOILBIN_PAIR_SUMS_AVX512).
#include <cstddef>

#include "engines/common/disc_loads.hpp"
#include "engines/reference/pair_forces.hpp"
#include "engines/reference/pair_incidence.hpp"

namespace soilbin::reference {

// A block's loads field by field: disc k in slot k - base, where base is the
// block's first disc rounded down to a group of PairIncidence::kLanes.
struct BlockLoads {
    static constexpr std::size_t kDiscs = 64;  // the most discs a block has
    std::size_t base = 0;
    alignas(64) double fx_N[kDiscs], fy_N[kDiscs], torque_Nm[kDiscs];
    alignas(64) double xx[kDiscs], xy[kDiscs], yy[kDiscs], xw[kDiscs], yw[kDiscs], ww[kDiscs];  // bonds::DampingMatrix

    LoadSum get(std::size_t k) const;
    void set(std::size_t k, const LoadSum& s);
};

// Opens the sums of discs [first, end) (a block: at most BlockLoads::kDiscs
// from first rounded down to a group) with their body loads (add_body_load).
void open_block_loads(const Discs& d, std::size_t first, std::size_t end, double gravity_m_per_s2,
                      double global_damping_per_s, BlockLoads& loads);

// Adds to each sum of discs [first, end) all its pairs, whose law the ring
// holds; the dashpots' terms only where `implicit` (bonds/implicit_damping.hpp).
void add_pair_sums(const PairIncidence& incidence, const PairRing& ring, const double* r_m, std::size_t first,
                   std::size_t end, bool implicit, BlockLoads& loads);

}  // namespace soilbin::reference
