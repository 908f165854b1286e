#pragma once
// Each disc's listed pairs in the order its load sum takes them: first those
// with lower discs, by the lower disc, then its own, by the other disc (the
// order of a plain serial loop over pairs i < j). A disc then sums its pairs
// itself, from what the law left in its thread's PairRing (pair_forces.hpp),
// instead of every pair adding to two sums in turn; the sums of eight discs
// run side by side (engines/reference/pair_sums.cpp).
//
// For eight discs side by side: discs 8g .. 8g + 7 are group g, and row t of
// a group holds the ring slot of each of its discs' t-th pair (from lower
// discs first, then its own), padded to the group's longest list with the
// ring's slot that stays zero. The slots stay until the list changes, so a
// step only reads them.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engines/reference/neighbour_list.hpp"

namespace soilbin::reference {

class PairIncidence {
public:
    static constexpr std::size_t kLanes = 8;

    // From the list just built, for `discs` discs swept in blocks that start
    // at multiples of `block` (or within one): the ring then needs room for
    // the pairs of a block's discs and of the `max_span` discs before it.
    void rebuild(const NeighbourList& list, std::size_t discs, std::size_t block);

    std::size_t ring_size() const { return ring_size_; }  // a power of two
    std::size_t groups() const { return rows_.size(); }
    // Group g's longest list of pairs (from lower discs and its own), and its
    // rows of ring slots, kLanes slots each.
    std::size_t rows(std::size_t g) const { return static_cast<std::size_t>(rows_[g]); }
    const std::int32_t* row_slots(std::size_t g) const { return row_slots_.data() + row_start_[g]; }
    // Per disc (kLanes per group, zero past the last disc): how many pairs
    // from lower discs (a row t < count is such a pair, the disc its second).
    const std::int32_t* lower_counts() const { return lower_.data(); }

    // Disc k's pairs in its sum's order: each(ring slot, whether k is the pair's second disc).
    template <class Each>
    void for_each_pair(std::size_t k, Each each) const {
        const std::int32_t* slots = row_slots(k / kLanes) + k % kLanes;
        for (std::int32_t t = 0; t < lower_[k] + own_[k]; ++t)
            each(static_cast<std::size_t>(slots[t * static_cast<std::int32_t>(kLanes)]), t < lower_[k]);
    }

private:
    std::size_t ring_size_ = 1;
    std::vector<std::size_t> row_start_{0};  // per group, and one past the last
    std::vector<std::int32_t> row_slots_;
    std::vector<std::int32_t> lower_, own_, filled_;  // per disc
    std::vector<std::int32_t> rows_;                  // per group
};

}  // namespace soilbin::reference
