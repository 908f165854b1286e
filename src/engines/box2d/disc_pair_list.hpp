#pragma once
// The disc pairs the hybrid's bond layer puts through the law each step, in
// flat arrays sorted by (i, j), i < j: every intact bond (a bond in tension
// does not touch, so no contact search would find it) and every pair that
// Box2D's broad phase holds as overlapping (broadphase_pairs.hpp). Each pair
// carries its bond (or -1) and its tangential spring e_s (eq. 4), which lives
// as long as the pair is listed. For the loads, each disc's pairs are also
// listed in ascending order of the other disc, so that a disc's sum runs in
// one order whatever the threads.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace soilbin::box2d {

class DiscPairList {
public:
    struct Pair {
        std::int32_t i, j, bond;
        double es_N;
        bool operator==(const Pair&) const = default;
    };

    // Lists `pairs` (sorted by (i, j), no repeats) over discs 0..discs-1.
    void reset(std::size_t discs, std::vector<Pair> pairs);
    // Whether (i, j), i < j, is listed.
    bool holds(std::int32_t i, std::int32_t j) const;
    // Drops the pairs p with keep[p] == 0 and lists the pairs (i, j) of
    // `added` (any order, repeats allowed, none listed already) with a zero
    // spring and the bond bond_of(i, j). Returns whether the list changed.
    bool update(const std::vector<std::uint8_t>& keep, std::vector<Pair>& added,
                const std::function<std::int32_t(std::int32_t, std::int32_t)>& bond_of);

    std::size_t size() const { return i_.size(); }
    const std::int32_t* first() const { return i_.data(); }
    const std::int32_t* second() const { return j_.data(); }
    const std::int32_t* bond() const { return bond_.data(); }
    double* springs_N() { return es_.data(); }
    const double* springs_N() const { return es_.data(); }

    // Disc k's pairs with lower discs (k is their j), ascending in i, then
    // with higher ones (k is their i), ascending in j: [begin, end) into
    // pairs_as_second() and pair ranges of the list itself.
    std::size_t as_second_begin(std::size_t k) const { return as_second_first_[k]; }
    std::size_t as_second_end(std::size_t k) const { return as_second_first_[k + 1]; }
    const std::int32_t* pairs_as_second() const { return as_second_.data(); }
    std::size_t as_first_begin(std::size_t k) const { return first_pair_[k]; }
    std::size_t as_first_end(std::size_t k) const { return first_pair_[k + 1]; }

private:
    void index();  // the per-disc ranges from the sorted arrays

    std::size_t discs_ = 0;
    std::vector<std::int32_t> i_, j_, bond_;
    std::vector<double> es_;
    std::vector<std::size_t> first_pair_;       // by disc: its first pair as i
    std::vector<std::size_t> as_second_first_;  // by disc: its first entry in as_second_
    std::vector<std::int32_t> as_second_;       // pair indices, grouped by j, ascending in i
};

}  // namespace soilbin::box2d
