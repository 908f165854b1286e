#pragma once
// Verlet list of disc pairs for the reference kernel, in two tiers.
//
// The listed pairs: every pair closer than r_i + r_j + skin, found through a
// cell grid (O(N)), rebuilt once some disc may have moved more than half the
// skin since the last build. Each pair carries its history (bond index, and
// its tangential spring in a flat array beside the list) across rebuilds.
//
// The active pairs, which the kernel sweeps (pairs(), first_pair(), ...): the
// listed pairs that can act before the next refresh, i.e. those with an
// intact bond, a tangential spring not zero, or closer than r_i + r_j +
// active skin. A listed pair left out is apart and unbonded until some disc
// has moved half the active skin, when the active pairs are chosen again from
// the listed ones (a refresh, cheaper than a rebuild). Until then it would
// add nothing (its law gives zero forces and a zero spring), so sweeping the
// active pairs gives the bits of sweeping them all. The list is rebuilt once
// the largest move at the last refresh (since the build) plus the largest
// move since may pass half the skin: at most half the active skin early.
//
// Refreshing pays only where it leaves many pairs out: in a loose bed, where
// most listed pairs are apart. In a dense one (the paper bed) it would cost
// more than it saves, so at each rebuild,
// where the active skin would keep more than kWorthFiltering of the listed
// pairs, every listed pair is active until the next rebuild.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "bonds/bond_table.hpp"
#include "engines/common/close_pairs.hpp"
#include "state/world.hpp"

namespace soilbin::reference {

struct PairEntry {
    std::int32_t i = 0, j = 0;  // i < j
    std::int32_t bond = -1;     // index in the BondTable, -1 if never bonded
};

class NeighbourList {
public:
    // A skin of 0 < active_skin_m <= skin_m; an active skin equal to the skin
    // makes every listed pair without a bond active.
    explicit NeighbourList(double skin_m) : NeighbourList(skin_m, skin_m) {}
    NeighbourList(double skin_m, double active_skin_m) : skin_m_(skin_m), active_skin_m_(active_skin_m) {}

    enum class Update { none, refreshed, rebuilt };
    static constexpr double kWorthFiltering = 0.5;
    // Forgets every pair and its history (after discs were added or removed).
    void reset();
    // Rebuilds the listed pairs if needed (or always when forced), or else
    // refreshes the active pairs if needed. A caller that has tracked the
    // largest squared move of any disc since the last refresh
    // (x - x_at_refresh, y - y_at_refresh) passes it; without one (negative)
    // the list scans the discs itself. `bonds` tells which bonds are intact;
    // without it every bonded pair counts as intact.
    Update update(const Discs& discs, bool force = false, double worst_move_sq_m2 = -1.0,
                  const bonds::BondTable* bonds = nullptr);
    // Gives each listed pair (i, j) that the table joins its bond (i < j, in
    // any order in the table) and the bond's handed-over spring, then
    // refreshes (after a rebuild, where the list is not of these discs).
    void link_bonds(const Discs& discs, const bonds::BondTable& bonds);
    // Sets every listed pair's spring to the one `springs` gives it (sorted
    // by (i, j); a pair absent: +0), then refreshes: a checkpoint's springs
    // on a list built afresh. Throws std::logic_error where a spring's pair
    // is not listed (it would have to touch, and so be).
    void restore_springs(const Discs& discs, const bonds::BondTable& bonds, const std::vector<PairSpring>& springs);
    // Where the discs were at the last refresh (every rebuild refreshes), m.
    const double* x_at_refresh() const { return x_at_refresh_.data(); }
    const double* y_at_refresh() const { return y_at_refresh_.data(); }

    // The active pairs (above), sorted by (i, j).
    std::vector<PairEntry>& pairs() { return active_.pairs; }
    const std::vector<PairEntry>& pairs() const { return active_.pairs; }
    // Active pair p's tangential spring e_s (eq. 4 history), N.
    std::vector<double>& springs_N() { return active_.es_N; }
    const std::vector<double>& springs_N() const { return active_.es_N; }
    // The active pairs whose first disc is k: [first_pair(k), first_pair(k + 1)).
    std::size_t first_pair(std::size_t k) const { return active_.first_pair[k]; }
    const std::size_t* first_pairs() const { return active_.first_pair.data(); }
    // The active pairs' discs as two flat arrays (for loops that run several pairs at once).
    const std::int32_t* first_discs() const { return active_.first_disc.data(); }
    const std::int32_t* second_discs() const { return active_.second_disc.data(); }
    // The largest j - i of an active pair.
    std::size_t max_span() const { return active_.max_span; }
    // Per active pair: 1 while its bond holds (from `bonds` at the refresh;
    // the caller clears it when the bond breaks, and sets it for a new one).
    std::vector<std::int32_t>& intact() { return active_.intact; }
    const std::vector<std::int32_t>& intact() const { return active_.intact; }

    // Every listed pair (where filtering, their springs and bonds as of the last refresh).
    const std::vector<PairEntry>& listed_pairs() const { return listed_in_active_ ? active_.pairs : pairs_; }
    // The largest disc radius at the last build, m.
    double largest_radius_m() const { return r_max_m_; }
    double skin_m() const { return skin_m_; }
    double active_skin_m() const { return active_skin_m_; }
    bool filtering() const { return filtering_; }  // whether the active pairs are fewer than the listed
    std::int64_t builds() const { return builds_; }
    std::int64_t refreshes() const { return refreshes_; }

private:
    struct Grid;
    struct BondState;
    // The discs' bounding box (of their centres, m) and largest radius.
    struct Extent {
        double x_lo = HUGE_VAL, x_hi = -HUGE_VAL, y_lo = HUGE_VAL, y_hi = -HUGE_VAL, r_max = 0.0;
        void add(double x, double y, double r) {
            x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
            y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
            r_max = std::max(r_max, r);
        }
        void add(const Extent& e) {
            x_lo = std::min(x_lo, e.x_lo), x_hi = std::max(x_hi, e.x_hi);
            y_lo = std::min(y_lo, e.y_lo), y_hi = std::max(y_hi, e.y_hi);
            r_max = std::max(r_max, e.r_max);
        }
    };
    // One thread's share of a rebuild (a cache line of its own: it grows its
    // vectors all the while).
    struct alignas(64) FoundPairs {
        Extent extent;  // of the thread's discs
        std::vector<PairEntry> pairs;
        std::vector<double> es_N;
        std::vector<std::uint8_t> active_flag, intact_flag;
        std::size_t active = 0;
        std::vector<std::size_t>
            first_of_disc;  // where each of the thread's discs' pairs start in `pairs`, and the end
        std::vector<std::int32_t> candidates;
    };
    // The active pairs, as the kernel reads them, and where each is listed.
    struct ActivePairs {
        std::vector<PairEntry> pairs;
        std::vector<double> es_N;
        std::vector<std::size_t> first_pair = std::vector<std::size_t>(1, 0);  // no discs yet
        std::vector<std::int32_t> first_disc, second_disc;
        std::vector<std::int32_t> intact;
        std::vector<std::size_t> listed;  // the listed pair behind each (while filtering)
        std::size_t max_span = 0;
    };
    static bool worth_filtering(std::size_t active, std::size_t listed) {
        return static_cast<double>(active) <= kWorthFiltering * static_cast<double>(listed);
    }
    void rebuild(const Discs& discs, const BondState& bonds);
    void find_pairs(const Discs& discs, const Grid& grid, const BondState& bonds, std::size_t first, std::size_t end,
                    FoundPairs& out) const;
    // The active pairs' springs and bonds back into the listed pairs.
    void keep_active_history();
    // Which listed pairs are active and which bonds hold, now (active_flag_, intact_flag_).
    void flag_pairs(const Discs& discs, const BondState& bonds);
    // The flagged pairs into the active pairs (all of them where not
    // filtering; where `may_stop_filtering`, first whether filtering pays).
    void choose_active(const Discs& discs, bool may_stop_filtering);
    std::size_t first_listed(std::size_t k) const;      // the first listed pair of disc k or after
    double worst_move_sq_m2(const Discs& discs) const;  // since the last refresh
    static double largest_move_sq_m2(const Discs& d, const double* x0, const double* y0, std::size_t first,
                                     std::size_t end);

    double skin_m_, active_skin_m_;
    std::vector<PairEntry> pairs_, scratch_;
    std::vector<double> es_N_, scratch_es_N_;
    std::vector<double> x_at_build_, y_at_build_, x_at_refresh_, y_at_refresh_;
    // The largest move of any disc between the last build and the last refresh, m.
    double moved_at_refresh_m_ = 0.0;
    bool filtering_ = true;
    bool listed_in_active_ = false;  // where not filtering: the listed pairs sit in active_, not in pairs_
    ActivePairs active_;
    std::vector<std::int32_t> cell_start_, cell_discs_;
    std::vector<std::int32_t> cell_column_, cell_row_;  // each disc's cell, as Grid::cell_of gives it
    std::vector<double> cell_x_, cell_y_, cell_r_;      // the discs' places and radii in cell order
    std::vector<FoundPairs> found_;
    std::vector<std::int32_t> cell_fill_;  // per thread and cell: its discs' count, then where the next goes
    std::vector<std::uint8_t> active_flag_, intact_flag_;  // per listed pair, at the last refresh
    std::vector<std::size_t> part_offsets_;
    double r_max_m_ = 0.0;
    std::int64_t builds_ = 0, refreshes_ = 0;
};

}  // namespace soilbin::reference
