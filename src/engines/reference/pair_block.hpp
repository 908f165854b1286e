#pragma once
// One block of listed pairs through the law, several pairs at a time: the
// pairs' discs laid out field by field from their records (disc_records.hpp),
// then the kinematics (bonds::disc_disc_kinematics) and the law
// (select_law.hpp) of each pair, with no branch, into flat arrays the sweep
// then adds to the discs one pair at a time. The lanes do the scalar
// operations in the scalar order, so every number is the one a pair-by-pair
// loop gives.
#include <cstdint>
#include <vector>

#include "bonds/contact_law.hpp"
#include "engines/reference/disc_records.hpp"
#include "engines/reference/neighbour_list.hpp"
#include "state/world.hpp"

namespace soilbin::reference {

// What the law gave the pairs [first, first + n) of the list: entry q is pair first + q.
struct PairBlock {
    std::vector<double> nx, ny;            // contact normal, i towards j
    std::vector<double> delta_m;           // eq. 1's overlap term
    std::vector<double> fn_N, fs_N;        // as bonds::PairForce
    std::vector<double> cn_Ns_per_m, cs_Ns_per_m;
    std::vector<std::int32_t> failed;      // a bonds::FailureMode, on the step the bond breaks
    // 0 when the pair is apart and not bonded: it adds nothing, and its spring
    // is cleared (pair_acts in engines/common/disc_loads.hpp).
    std::vector<std::int32_t> acts;
    // The discs of kTile pairs at a time, field by field (disc_records.hpp): i's and j's.
    static constexpr std::size_t kTile = 64;
    alignas(64) double rows_i[kDiscFields][kTile];
    alignas(64) double rows_j[kDiscFields][kTile];

    void reserve(std::size_t n);
};

// Evaluates pairs [first_pair, end_pair) into `block`, and advances their
// springs in the list; intact[p] is 1 while pair p's bond holds. A pair
// reaching disc end_disc or beyond is left alone (its lane reads its first
// disc twice, and is not used): it was evaluated before, and its second disc
// may be moving.
void evaluate_pair_block(const bonds::LawParams& law, double dt_s, const DiscRecords& records,
                         const std::int32_t* intact, NeighbourList& list, std::size_t first_pair,
                         std::size_t end_pair, std::size_t end_disc, PairBlock& block);

}  // namespace soilbin::reference
