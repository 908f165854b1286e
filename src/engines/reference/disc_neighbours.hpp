#pragma once
// The pair list (neighbour_list.hpp) seen from each disc, sixteen discs side
// by side, for the kernel that sums every disc's pairs into that disc alone
// (group_pairs.hpp).
//
// Discs 16g ... 16g + 15 form group g. The group's entries come in slots of
// sixteen, one entry per disc: slot s holds each disc's s-th pair, in
// ascending order of the other disc (the order of the disc's sum). A disc
// with fewer pairs than the group's busiest gets padding entries. So every
// pair has two entries, one with each of its discs, and each entry keeps its
// own copy of the pair's tangential spring and intact flag: seen from either
// disc the kinematics and the law give the same numbers, bit for bit
// (tests/engines/reference/group_pairs_test.cpp), so the two copies stay
// equal and neither disc waits for the other's.
//
// Sixteen: the pair loop mixes 32-bit and 64-bit values, so GCC runs it
// sixteen lanes at a time with AVX-512; a group of that size fills them.
#include <cstdint>
#include <vector>

#include "engines/reference/neighbour_list.hpp"
#include "state/world.hpp"

namespace soilbin::reference {

class DiscNeighbours {
public:
    static constexpr std::size_t kLanes = 16;
    // What an entry is to its disc (role()).
    static constexpr std::int32_t kPadding = 0;
    static constexpr std::int32_t kSecond = 1;  // the disc is the pair's second disc j
    static constexpr std::int32_t kFirst = 2;   // the disc is the pair's first disc i, which records failures

    // From the pair list (its springs too), with intact[p] 1 while pair p's bond holds.
    void build(const NeighbourList& list, const std::vector<std::int32_t>& intact, const Discs& discs);
    // The springs back into the list, from each pair's first disc (before the
    // list is rebuilt, which carries them over to its new pairs).
    void write_back_springs(NeighbourList& list) const;

    std::size_t groups() const { return group_entry_.empty() ? 0 : group_entry_.size() - 1; }
    std::size_t first_entry(std::size_t g) const { return group_entry_[g]; }
    std::size_t slots(std::size_t g) const { return (group_entry_[g + 1] - group_entry_[g]) / kLanes; }

    // Entry e: the other disc (a padding entry names its own disc), its
    // radius (m), the role, the listed pair (-1 for padding), the intact
    // flag (1 while the bond holds) and the tangential spring (N).
    const std::int32_t* other() const { return other_.data(); }
    const double* other_r_m() const { return other_r_m_.data(); }
    const std::int32_t* role() const { return role_.data(); }
    const std::int32_t* pair() const { return pair_.data(); }
    std::int32_t* intact() { return intact_.data(); }
    double* springs_N() { return es_N_.data(); }

private:
    std::vector<std::size_t> group_entry_;
    std::vector<std::int32_t> other_, role_, pair_, intact_;
    std::vector<double> other_r_m_, es_N_;
    // A rebuild's scratch: each disc's pairs with lower discs.
    std::vector<std::size_t> first_lower_, fill_;
    std::vector<std::int32_t> lower_;
};

}  // namespace soilbin::reference
