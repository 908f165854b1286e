#pragma once
// Verlet list of disc pairs for the reference kernel: every pair closer than
// r_i + r_j + skin, found through a cell grid (O(N)), rebuilt once some disc
// has moved more than half the skin since the last build. Each pair carries
// its history (bond index, and its tangential spring in a flat array beside
// the list) across rebuilds.
#include <cstdint>
#include <vector>

#include "state/world.hpp"

namespace soilbin::reference {

struct PairEntry {
    std::int32_t i = 0, j = 0;   // i < j
    std::int32_t bond = -1;      // index in the BondTable, -1 if never bonded
};

class NeighbourList {
public:
    explicit NeighbourList(double skin_m) : skin_m_(skin_m) {}

    // Forgets every pair and its history (after discs were added or removed).
    void reset() { pairs_.clear(); es_N_.clear(); x_at_build_.clear(); first_pair_.clear(); }
    // Rebuilds if needed (or always when forced); returns true if it rebuilt.
    // A caller that has tracked the largest squared move of any disc since
    // the last build (x - x_at_build, y - y_at_build) passes it; without one
    // (negative) the list scans the discs itself.
    bool update(const Discs& discs, bool force = false, double worst_move_sq_m2 = -1.0);
    // Where the discs were at the last build, m.
    const double* x_at_build() const { return x_at_build_.data(); }
    const double* y_at_build() const { return y_at_build_.data(); }

    std::vector<PairEntry>& pairs() { return pairs_; }
    // Pair p's tangential spring e_s (eq. 4 history), N.
    std::vector<double>& springs_N() { return es_N_; }
    const std::vector<double>& springs_N() const { return es_N_; }
    // The pairs whose first disc is k: [first_pair(k), first_pair(k + 1)).
    std::size_t first_pair(std::size_t k) const { return first_pair_[k]; }
    const std::size_t* first_pairs() const { return first_pair_.data(); }
    const std::vector<PairEntry>& pairs() const { return pairs_; }
    // The pairs' discs as two flat arrays (for loops that run several pairs at once).
    const std::int32_t* first_discs() const { return first_disc_.data(); }
    const std::int32_t* second_discs() const { return second_disc_.data(); }
    // The largest j - i of a listed pair.
    std::size_t max_span() const { return max_span_; }
    // The largest disc radius at the last build, m.
    double largest_radius_m() const { return r_max_m_; }
    double skin_m() const { return skin_m_; }
    std::int64_t builds() const { return builds_; }

private:
    struct Grid;
    // One thread's share of a rebuild (a cache line of its own: it grows its
    // vectors all the while).
    struct alignas(64) FoundPairs {
        std::vector<PairEntry> pairs;
        std::vector<double> es_N;
        std::vector<std::int32_t> candidates;
        std::size_t max_span = 0;
    };
    void rebuild(const Discs& discs);
    void find_pairs(const Discs& discs, const Grid& grid, std::size_t first, std::size_t end, FoundPairs& out) const;
    bool moved_too_far(const Discs& discs) const;
    double rebuild_move_sq_m2() const { return 0.25 * skin_m_ * skin_m_; }  // half the skin, squared

    double skin_m_;
    std::vector<PairEntry> pairs_, scratch_;
    std::vector<double> es_N_, scratch_es_N_;
    std::vector<double> x_at_build_, y_at_build_;
    std::vector<std::int32_t> cell_start_, cell_discs_, cell_index_;
    std::vector<double> cell_x_, cell_y_, cell_r_;  // the discs' places and radii in cell order
    std::vector<FoundPairs> found_;
    std::vector<std::int32_t> fill_;
    std::vector<std::size_t> first_pair_, part_offsets_;
    std::vector<std::int32_t> first_disc_, second_disc_;
    std::size_t max_span_ = 0;
    double r_max_m_ = 0.0;
    std::int64_t builds_ = 0;
};

}  // namespace soilbin::reference
