#pragma once
// One block of listed pairs through the law, several pairs at a time: the
// pairs' discs laid out field by field from their records (disc_records.hpp)
// and what the law takes of each pair found from them (PairRow), then the
// kinematics (bonds::disc_disc_kinematics_from) and the law
// (select_law.hpp) of each pair, with no branch, into the thread's PairRing,
// from which each disc then sums its pairs (pair_sums.hpp). The lanes do the scalar
// operations in the scalar order, so every number is the one a pair-by-pair
// loop gives.
#include <cstdint>
#include <vector>

#include "bonds/contact_law.hpp"
#include "engines/reference/disc_records.hpp"
#include "engines/reference/neighbour_list.hpp"
#include "engines/reference/pair_forces.hpp"
#include "state/world.hpp"

namespace soilbin::reference {

// What the law takes of a pair (bonds::disc_disc_kinematics_from), found as
// its discs are laid out side by side, where the divider runs beside the
// transposes instead of holding up the law: the separation x_j - x_i (m), the
// relative velocity v_j - v_i (m/s), w_i r_i + w_j r_j (m/s), r_i + r_j (m),
// the squared distance (m^2), the distance (m) and its inverse (1/m).
enum PairRow { kSepX, kSepY, kDvx, kDvy, kSpin, kSumR, kDistSq, kDist, kInverseDist, kPairRows };

// The per-pair results of one block of listed pairs that the sweep needs
// besides the forces (which go to the thread's PairRing): entry q is pair
// first + q.
struct PairBlock {
    // As wide as a double, so that the law's loop keeps eight pairs to a vector.
    std::vector<std::int64_t> failed;  // a bonds::FailureMode, on the step the bond breaks
    std::int64_t touching_pairs = 0;   // the block's pairs whose discs overlap (this thread's pairs)
    bool any_failed = false;
    // kTile pairs at a time: what the law takes of each (PairRow by PairRow);
    // 1 where the bond holds; 1 where the pair reaches past the thread's discs.
    static constexpr std::size_t kTile = 64;
    alignas(64) double rows[kPairRows][kTile];
    alignas(64) std::int64_t bonded[kTile], reaches_past_end[kTile];
    alignas(64) double springs_N[kTile];  // the tangential springs of pairs taken from anywhere in the list
    // The tile's forces, field by field, before they go into the ring's records.
    alignas(64) double forces[kPairFields][kTile];

    // Room for n pairs' failures, and the counts cleared, for a new block.
    void start(std::size_t n);
};

// Evaluates pairs [first_pair, end_pair) into `ring` (slot by slot) and
// `block`, and advances their springs in the list; intact[p] is 1 while pair
// p's bond holds. A pair reaching disc end_disc or beyond was evaluated
// before by the thread of its second disc, which may be moving it now: it is
// not evaluated again (its lane reads its first disc twice, and is not used),
// and its forces are copied from `kept` (indexed by pair). Where no pair of
// the block can reach that far, `kept` is null.
void evaluate_pair_block(const bonds::LawParams& law, double dt_s, const DiscRecords& records,
                         const std::int32_t* intact, NeighbourList& list, std::size_t first_pair, std::size_t end_pair,
                         std::size_t end_disc, const PairForces* kept, PairRing& ring, PairBlock& block);

// The same for m <= PairBlock::kTile pairs named by their place in the list
// (pairs[q]), their discs read from `d`: the block's forces and failures are
// then entry q's.
void evaluate_listed_pairs(const bonds::LawParams& law, double dt_s, const Discs& d, const std::int32_t* intact,
                           NeighbourList& list, const std::int32_t* pairs, std::size_t m, PairBlock& block);

}  // namespace soilbin::reference
