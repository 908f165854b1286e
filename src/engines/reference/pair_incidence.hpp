#pragma once
// Each disc's listed pairs in the order its load sum takes them: first those
// with lower discs, by the lower disc, then its own, by the other disc (the
// order of a plain serial loop over pairs i < j). A disc then sums its pairs
// itself, from what the law left in its thread's PairRing (pair_forces.hpp),
// instead of every pair adding to two sums in turn; the sums of eight discs
// run side by side (engines/reference/pair_sums.cpp).
//
// A disc's own pairs are consecutive in the list, so only the pairs from
// lower discs are laid out, for eight discs side by side: discs 8g .. 8g + 7
// are group g, and row t of a group holds the ring slot of each of its
// discs' t-th pair from a lower disc, padded to the group's longest such list
// with the ring's slot that stays zero.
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
    std::size_t groups() const { return lower_start_.size() - 1; }
    // Group g's rows of pairs from lower discs, kLanes slots each.
    std::size_t lower_rows(std::size_t g) const { return (lower_start_[g + 1] - lower_start_[g]) / kLanes; }
    const std::int32_t* lower_slots(std::size_t g) const { return lower_slots_.data() + lower_start_[g]; }
    // Group g's longest list of pairs (from lower discs and its own).
    std::size_t rows(std::size_t g) const { return rows_[g]; }
    // Per disc (kLanes per group, zero past the last disc): how many pairs
    // from lower discs, and its own pairs' first place in the list and count.
    const std::int32_t* lower_counts() const { return lower_.data(); }
    const std::int32_t* own_firsts() const { return own_first_.data(); }
    const std::int32_t* own_counts() const { return own_.data(); }

    // Disc k's pairs in its sum's order: each(ring slot, whether k is the pair's second disc).
    template <class Each>
    void for_each_pair(std::size_t k, Each each) const {
        const std::int32_t* lower = lower_slots(k / kLanes) + k % kLanes;
        for (std::int32_t t = 0; t < lower_[k]; ++t) each(static_cast<std::size_t>(lower[t * kLanes]), true);
        for (std::int32_t q = 0; q < own_[k]; ++q)
            each(static_cast<std::size_t>(own_first_[k] + q) & (ring_size_ - 1), false);
    }

private:
    std::size_t ring_size_ = 1;
    std::vector<std::size_t> lower_start_{0};
    std::vector<std::int32_t> lower_slots_;
    std::vector<std::int32_t> lower_, own_first_, own_, filled_;  // per disc
    std::vector<std::int32_t> rows_;                              // per group
};

}  // namespace soilbin::reference
