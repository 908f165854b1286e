#pragma once
// Each disc's listed pairs in the order its load sum takes them: first those
// with lower discs, by the lower disc, then its own, by the other disc (the
// order of a plain serial loop over pairs i < j). A disc then sums its pairs
// itself, from what the law left in its thread's PairRing (pair_forces.hpp),
// instead of every pair adding to two sums in turn; the sums of eight discs
// run side by side (engines/reference/pair_sums.hpp).
//
// The layout is for those eight: discs 8g .. 8g + 7 are group g, and row t of
// a group holds entry t of each of its discs' lists, padded to the group's
// longest list with the ring's slot that stays zero. An entry is a pair's
// ring slot shifted left by one; bit 0 is set where the disc is the pair's
// second disc (which takes the opposite force, and the lever -r).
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
    std::size_t groups() const { return group_start_.size() - 1; }
    // Group g's rows, kLanes entries each.
    std::size_t rows(std::size_t g) const { return (group_start_[g + 1] - group_start_[g]) / kLanes; }
    const std::int32_t* entries(std::size_t g) const { return entries_.data() + group_start_[g]; }

private:
    std::size_t ring_size_ = 1;
    std::vector<std::size_t> group_start_{0};
    std::vector<std::int32_t> entries_;
    std::vector<std::int32_t> lower_, filled_;  // per disc: pairs with a lower disc; entries placed
};

}  // namespace soilbin::reference
