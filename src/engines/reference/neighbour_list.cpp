#include "engines/reference/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include <omp.h>

#if defined(__AVX512F__)
#include "engines/reference/record_rows.hpp"  // immintrin.h, its GCC warnings silenced
#endif

#include "engines/reference/resize_with_room.hpp"

namespace soilbin::reference {

// Whether a pair's bond holds: it has one and, where a table is given, the
// table says so; read without a branch (a pair without a bond reads bond 0,
// or a stand-in where the table is empty).
struct NeighbourList::BondState {
    static constexpr bonds::FailureMode kNoTable[1] = {bonds::FailureMode::none};
    const bonds::FailureMode* modes;
    bool every_bond_holds;
    explicit BondState(const bonds::BondTable* table)
        : modes(table && table->size() > 0 ? table->modes() : kNoTable), every_bond_holds(!table) {}
    bool intact(std::int32_t bond) const {
        const bool has_bond = bond >= 0;
        return has_bond & (every_bond_holds | (modes[has_bond ? bond : 0] == bonds::FailureMode::none));
    }
};

namespace {
// A listed pair's place among the active ones (neighbour_list.hpp): its bond
// holds, it has a spring, or it is within the active skin of touching.
inline bool may_act(bool intact, double es_N, double dx_m, double dy_m, double active_cutoff_m) {
    return intact | (es_N != 0.0) | (dx_m * dx_m + dy_m * dy_m < active_cutoff_m * active_cutoff_m);
}
}  // namespace

void NeighbourList::reset() {
    pairs_.clear();
    es_N_.clear();
    for (auto* v : {&x_at_build_, &y_at_build_, &x_at_refresh_, &y_at_refresh_}) v->clear();
    moved_at_refresh_m_ = 0.0;
    active_ = ActivePairs{};
    listed_in_active_ = false;
    filtering_ = true;
}

NeighbourList::Update NeighbourList::update(const Discs& discs, bool force, double worst_move_sq_m2,
                                            const bonds::BondTable* bonds) {
    const auto rebuild_all = [&] {
        keep_active_history();
        rebuild(discs, BondState(bonds));
        return Update::rebuilt;
    };
    if (force || discs.size() != x_at_build_.size()) return rebuild_all();
    const double moved_m = std::sqrt(worst_move_sq_m2 < 0.0 ? this->worst_move_sq_m2(discs) : worst_move_sq_m2);
    // No disc has moved farther than this since the build, and the bound
    // exceeds the largest move by at most what the discs moved between the
    // refreshes since: half the active skin.
    if (moved_at_refresh_m_ + moved_m > 0.5 * skin_m_) return rebuild_all();
    if (!filtering_ || moved_m <= 0.5 * active_skin_m_) return Update::none;
    keep_active_history();
    flag_pairs(discs, BondState(bonds));
    choose_active(discs, false);
    return Update::refreshed;
}

void NeighbourList::link_bonds(const Discs& discs, const bonds::BondTable& table) {
    if (discs.size() != x_at_build_.size()) update(discs, true, -1.0, &table);
    keep_active_history();
    // The bonds in (i, j) order, the list's (installed bonds already are; a
    // renumbered bed's need not be); of two bonds of one pair the later wins, as before.
    std::vector<std::int32_t> by_pair(table.size());
    std::iota(by_pair.begin(), by_pair.end(), 0);
    std::stable_sort(by_pair.begin(), by_pair.end(), [&](std::int32_t a, std::int32_t b) {
        return std::pair(table.first(a), table.second(a)) < std::pair(table.first(b), table.second(b));
    });
    std::size_t p = 0;
    for (const std::int32_t b : by_pair) {
        const std::int32_t i = table.first(b), j = table.second(b);
        while (p < pairs_.size() && (pairs_[p].i < i || (pairs_[p].i == i && pairs_[p].j < j))) ++p;
        if (p < pairs_.size() && pairs_[p].i == i && pairs_[p].j == j) {
            pairs_[p].bond = static_cast<std::int32_t>(b);
            es_N_[p] = table.shear_spring_N(b);  // the spring the bond was handed over with
        }
    }
    flag_pairs(discs, BondState(&table));
    choose_active(discs, true);
}

void NeighbourList::restore_springs(const Discs& discs, const bonds::BondTable& table,
                                    const std::vector<PairSpring>& springs) {
    keep_active_history();
    std::fill(es_N_.begin(), es_N_.end(), 0.0);
    std::size_t p = 0;
    for (const PairSpring& s : springs) {
        while (p < pairs_.size() && (pairs_[p].i < s.i || (pairs_[p].i == s.i && pairs_[p].j < s.j))) ++p;
        if (p == pairs_.size() || pairs_[p].i != s.i || pairs_[p].j != s.j)
            throw std::logic_error("a restored spring on the pair (" + std::to_string(s.i) + ", " +
                                   std::to_string(s.j) + "), which the neighbour list does not hold");
        es_N_[p] = s.es_N;
    }
    flag_pairs(discs, BondState(&table));
    choose_active(discs, true);
}

double NeighbourList::worst_move_sq_m2(const Discs& d) const {
    return largest_move_sq_m2(d, x_at_refresh_.data(), y_at_refresh_.data(), 0, d.size());
}

double NeighbourList::largest_move_sq_m2(const Discs& d, const double* x0, const double* y0, std::size_t first,
                                         std::size_t end) {
    const double *x = d.x_m.data(), *y = d.y_m.data();
    double worst_sq = 0.0;  // found without an early exit, so that it runs several discs at once
#pragma omp simd reduction(max : worst_sq)
    for (std::size_t k = first; k < end; ++k) {
        const double dx = x[k] - x0[k], dy = y[k] - y0[k];
        worst_sq = std::max(worst_sq, dx * dx + dy * dy);
    }
    return worst_sq;
}

std::size_t NeighbourList::first_listed(std::size_t k) const {
    return static_cast<std::size_t>(std::lower_bound(pairs_.begin(), pairs_.end(), static_cast<std::int32_t>(k),
                                                     [](const PairEntry& e, std::int32_t i) { return e.i < i; }) -
                                    pairs_.begin());
}

void NeighbourList::keep_active_history() {
    ActivePairs& a = active_;
    if (listed_in_active_) {  // every listed pair was active, in place
        pairs_.swap(a.pairs);
        es_N_.swap(a.es_N);
        listed_in_active_ = false;
        return;
    }
    const auto n = static_cast<std::ptrdiff_t>(a.pairs.size());
#pragma omp parallel for schedule(static) if (n > 100000)
    for (std::ptrdiff_t q = 0; q < n; ++q) {
        const std::size_t p = a.listed[static_cast<std::size_t>(q)];
        es_N_[p] = a.es_N[static_cast<std::size_t>(q)];
        pairs_[p].bond = a.pairs[static_cast<std::size_t>(q)].bond;
    }
}

void NeighbourList::flag_pairs(const Discs& d, const BondState& bonds) {
    const std::size_t listed = pairs_.size();
    resize_with_room(active_flag_, listed);
    resize_with_room(intact_flag_, listed);
    const double *x = d.x_m.data(), *y = d.y_m.data(), *r = d.r_m.data();
    const double active_skin_m = active_skin_m_;
    const auto m = static_cast<std::ptrdiff_t>(listed);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t p = 0; p < m; ++p) {
        const PairEntry& e = pairs_[static_cast<std::size_t>(p)];
        const auto i = static_cast<std::size_t>(e.i), j = static_cast<std::size_t>(e.j);
        const double dx = x[j] - x[i], dy = y[j] - y[i], cutoff = r[i] + r[j] + active_skin_m;
        const bool intact = bonds.intact(e.bond);
        intact_flag_[static_cast<std::size_t>(p)] = intact;
        active_flag_[static_cast<std::size_t>(p)] = may_act(intact, es_N_[static_cast<std::size_t>(p)], dx, dy, cutoff);
    }
}

void NeighbourList::choose_active(const Discs& d, bool may_stop_filtering) {
    ++refreshes_;
    const std::size_t n = d.size(), listed = pairs_.size();
    x_at_refresh_ = d.x_m;
    y_at_refresh_ = d.y_m;
    ActivePairs& a = active_;
    a.first_pair.resize(n + 1);
    a.max_span = 0;
    double moved_sq = 0.0;
    std::vector<std::size_t>& offsets = part_offsets_;
#pragma omp parallel reduction(max : moved_sq)
    {
        // Each thread takes the pairs of a range of first discs (the list is
        // sorted by i), counts its choice, then copies it into place.
        const auto threads = static_cast<std::size_t>(omp_get_num_threads());
        const auto thread = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t k0 = n * thread / threads, k1 = n * (thread + 1) / threads;
        const std::size_t p0 = first_listed(k0), p1 = first_listed(k1);
        std::size_t chosen = 0;
        for (std::size_t p = p0; p < p1; ++p) chosen += active_flag_[p];
        moved_sq = largest_move_sq_m2(d, x_at_build_.data(), y_at_build_.data(), k0, k1);
#pragma omp single
        offsets.assign(threads + 1, 0);
        offsets[thread + 1] = chosen;
#pragma omp barrier
#pragma omp single
        {
            for (std::size_t t = 0; t < threads; ++t) offsets[t + 1] += offsets[t];
            if (may_stop_filtering) filtering_ = worth_filtering(offsets[threads], listed);
            if (!filtering_)
                for (std::size_t t = 0; t < threads; ++t) offsets[t + 1] = first_listed(n * (t + 1) / threads);
            const std::size_t total = offsets[threads];
            for (auto* v : {&a.first_disc, &a.second_disc, &a.intact}) resize_with_room(*v, total);
            resize_with_room(a.pairs, total);
            resize_with_room(a.es_N, total);
            resize_with_room(a.listed, total);
            a.first_pair[n] = total;
        }
        const bool every_pair = !filtering_;
        std::size_t q = offsets[thread], span = 0;
        for (std::size_t k = k0, p = p0; k < k1; ++k) {
            a.first_pair[k] = q;
            for (; p < p1 && static_cast<std::size_t>(pairs_[p].i) == k; ++p) {
                if (!every_pair && !active_flag_[p]) continue;
                const PairEntry& e = pairs_[p];
                a.pairs[q] = e;
                a.es_N[q] = es_N_[p];
                a.intact[q] = intact_flag_[p];
                a.first_disc[q] = e.i, a.second_disc[q] = e.j;
                a.listed[q] = p;
                span = std::max(span, static_cast<std::size_t>(e.j - e.i));
                ++q;
            }
        }
#pragma omp critical
        a.max_span = std::max(a.max_span, span);
    }
    moved_at_refresh_m_ = std::sqrt(moved_sq);
}

// The cell grid of a rebuild: cells no smaller than the cutoff over the discs' bounding box.
struct NeighbourList::Grid {
    double x_lo, y_lo, cell;
    int nx, ny;
    void cell_of(const Discs& d, std::size_t k, int& cx, int& cy) const {
        cx = std::min(nx - 1, static_cast<int>((d.x_m[k] - x_lo) / cell));
        cy = std::min(ny - 1, static_cast<int>((d.y_m[k] - y_lo) / cell));
    }
};

void NeighbourList::rebuild(const Discs& d, const BondState& bonds) {
    ++builds_;
    const std::size_t n = d.size();
    moved_at_refresh_m_ = 0.0;
    ActivePairs& a = active_;
    a.first_pair.assign(n + 1, 0);
    a.max_span = 0;
    if (n == 0) {
        for (auto* v : {&x_at_build_, &y_at_build_, &x_at_refresh_, &y_at_refresh_}) v->clear();
        pairs_.clear();
        es_N_.clear();
        for (auto* v : {&a.first_disc, &a.second_disc, &a.intact}) v->clear();
        a.pairs.clear();
        a.es_N.clear();
        a.listed.clear();
        r_max_m_ = 0.0;
        ++refreshes_;
        return;
    }
    for (auto* v : {&x_at_build_, &y_at_build_, &x_at_refresh_, &y_at_refresh_, &cell_x_, &cell_y_, &cell_r_})
        v->resize(n);
    for (auto* v : {&cell_column_, &cell_row_}) v->resize(n);
    cell_discs_.resize(n);
    found_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    std::vector<std::size_t>& offsets = part_offsets_;
    Grid grid{};
    std::size_t cells = 0;
#pragma omp parallel
    {
        const auto threads = static_cast<std::size_t>(omp_get_num_threads());
        const auto thread = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t first = n * thread / threads, end = n * (thread + 1) / threads;
        FoundPairs& mine = found_[thread];
        // This thread's discs: where the list is built, and the bed's extent.
        std::copy(d.x_m.begin() + first, d.x_m.begin() + end, x_at_build_.begin() + first);
        std::copy(d.y_m.begin() + first, d.y_m.begin() + end, y_at_build_.begin() + first);
        std::copy(d.x_m.begin() + first, d.x_m.begin() + end, x_at_refresh_.begin() + first);
        std::copy(d.y_m.begin() + first, d.y_m.begin() + end, y_at_refresh_.begin() + first);
        mine.extent = Extent{};
        for (std::size_t k = first; k < end; ++k) mine.extent.add(d.x_m[k], d.y_m[k], d.r_m[k]);
#pragma omp barrier
#pragma omp single
        {
            Extent all;
            for (std::size_t t = 0; t < threads; ++t) all.add(found_[t].extent);
            r_max_m_ = all.r_max;
            grid = Grid{all.x_lo, all.y_lo, 2.0 * r_max_m_ + skin_m_, 1, 1};
            grid.nx = std::max(1, static_cast<int>((all.x_hi - all.x_lo) / grid.cell) + 1);
            grid.ny = std::max(1, static_cast<int>((all.y_hi - all.y_lo) / grid.cell) + 1);
            cells = static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny);
            cell_start_.assign(cells + 1, 0);
            cell_fill_.assign(threads * cells, 0);
        }
        // Counting sort of discs into cells: each thread counts its discs,
        // then puts them after the earlier threads' of each cell, so that a
        // cell's discs are in ascending order whatever the threads.
        std::int32_t* fill = cell_fill_.data() + thread * cells;
        // Cells are numbered column by column, as the discs are (strips).
        const auto cell_of_disc = [&](std::size_t k) { return cell_column_[k] * grid.ny + cell_row_[k]; };
        for (std::size_t k = first; k < end; ++k) {
            int cx, cy;
            grid.cell_of(d, k, cx, cy);
            cell_column_[k] = cx, cell_row_[k] = cy;
            ++fill[cell_of_disc(k)];
        }
#pragma omp barrier
#pragma omp single
        {
            std::int32_t at = 0;
            for (std::size_t c = 0; c < cells; ++c) {
                for (std::size_t t = 0; t < threads; ++t) {
                    const std::int32_t count = cell_fill_[t * cells + c];
                    cell_fill_[t * cells + c] = at;
                    at += count;
                }
                cell_start_[c + 1] = at;
            }
        }
        for (std::size_t k = first; k < end; ++k)
            cell_discs_[static_cast<std::size_t>(fill[cell_of_disc(k)]++)] = static_cast<std::int32_t>(k);
#pragma omp barrier
        // The discs' places and radii in the same order, so that the search reads them in a row.
        for (std::size_t s = first; s < end; ++s) {
            const auto k = static_cast<std::size_t>(cell_discs_[s]);
            cell_x_[s] = d.x_m[k], cell_y_[s] = d.y_m[k], cell_r_[s] = d.r_m[k];
        }
#pragma omp barrier
        // Each thread lists the pairs of a range of first discs; the ranges,
        // one after the other, are the list sorted by (i, j) whatever the
        // threads. Then each copies its part into place: straight into the
        // active pairs where every listed pair is active, else into the
        // listed pairs, of which the active ones are then chosen.
        find_pairs(d, grid, bonds, first, end, mine);
#pragma omp barrier
#pragma omp single
        {
            offsets.assign(threads + 1, 0);
            std::size_t active = 0;
            for (std::size_t t = 0; t < threads; ++t) {
                offsets[t + 1] = offsets[t] + found_[t].pairs.size();
                active += found_[t].active;
            }
            const std::size_t total = offsets[threads];
            filtering_ = worth_filtering(active, total);
            if (filtering_) {
                resize_with_room(scratch_, total);
                resize_with_room(scratch_es_N_, total);
                resize_with_room(active_flag_, total);
                resize_with_room(intact_flag_, total);
            } else {
                resize_with_room(a.pairs, total);
                resize_with_room(a.es_N, total);
                for (auto* v : {&a.first_disc, &a.second_disc, &a.intact}) resize_with_room(*v, total);
                a.first_pair[n] = total;
            }
        }
        std::size_t p = offsets[thread], span = 0;
        if (filtering_) {
            std::copy(mine.pairs.begin(), mine.pairs.end(), scratch_.begin() + static_cast<std::ptrdiff_t>(p));
            std::copy(mine.es_N.begin(), mine.es_N.end(), scratch_es_N_.begin() + static_cast<std::ptrdiff_t>(p));
            std::copy(mine.active_flag.begin(), mine.active_flag.end(),
                      active_flag_.begin() + static_cast<std::ptrdiff_t>(p));
            std::copy(mine.intact_flag.begin(), mine.intact_flag.end(),
                      intact_flag_.begin() + static_cast<std::ptrdiff_t>(p));
        } else {
            const std::size_t m = mine.pairs.size();
            for (std::size_t i = first; i < end; ++i) a.first_pair[i] = p + mine.first_of_disc[i - first];
            std::copy(mine.pairs.begin(), mine.pairs.end(), a.pairs.begin() + static_cast<std::ptrdiff_t>(p));
            std::copy(mine.es_N.begin(), mine.es_N.end(), a.es_N.begin() + static_cast<std::ptrdiff_t>(p));
            std::copy(mine.intact_flag.begin(), mine.intact_flag.end(),
                      a.intact.begin() + static_cast<std::ptrdiff_t>(p));
            std::int32_t *first_disc = a.first_disc.data() + p, *second_disc = a.second_disc.data() + p;
            std::int32_t widest = 0;
            for (std::size_t q = 0; q < m; ++q) {
                const PairEntry& e = mine.pairs[q];
                first_disc[q] = e.i, second_disc[q] = e.j;
                widest = std::max(widest, e.j - e.i);
            }
            span = static_cast<std::size_t>(widest);
        }
#pragma omp critical
        a.max_span = std::max(a.max_span, span);
    }
    if (filtering_) {
        pairs_.swap(scratch_);
        es_N_.swap(scratch_es_N_);
        choose_active(d, false);
    } else {
        listed_in_active_ = true;  // the listed pairs are the active ones, in place
        ++refreshes_;
    }
}

// The pairs whose first disc is in [first, end), sorted by (i, j), each with
// the history it had in the previous list, and whether it is active.
void NeighbourList::find_pairs(const Discs& d, const Grid& grid, const BondState& bonds, std::size_t first,
                               std::size_t end, FoundPairs& out) const {
    out.pairs.clear();
    out.es_N.clear();
    out.active_flag.clear();
    out.intact_flag.clear();
    out.active = 0;
    out.first_of_disc.resize(end - first + 1);
    // Cursor into the previous list, sorted the same way.
    std::size_t old =
        static_cast<std::size_t>(std::lower_bound(pairs_.begin(), pairs_.end(), static_cast<std::int32_t>(first),
                                                  [](const PairEntry& p, std::int32_t i) { return p.i < i; }) -
                                 pairs_.begin());
    const double *x = d.x_m.data(), *y = d.y_m.data(), *r = d.r_m.data();
    const std::int32_t *cell_start = cell_start_.data(), *cell_discs = cell_discs_.data();
    const double skin_m = skin_m_, active_skin_m = active_skin_m_;
    std::size_t most_in_cells = 0;  // candidates' room: the discs of any nine cells, and a vector's spare
    for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c)
        most_in_cells = std::max(most_in_cells, static_cast<std::size_t>(cell_start[c + 1] - cell_start[c]));
    out.candidates.resize(9 * most_in_cells + 8);
    std::int32_t* candidates = out.candidates.data();
    const double *cell_x = cell_x_.data(), *cell_y = cell_y_.data(), *cell_r = cell_r_.data();
    for (std::size_t i = first; i < end; ++i) {
        const int cx = cell_column_[i], cy = cell_row_[i];
        const auto self = static_cast<std::int32_t>(i);
        const double xi = x[i], yi = y[i], ri = r[i];
        // The three cells of a column of the grid are one run of the cell
        // order; every disc of the three runs is tested, without a branch.
        std::size_t found = 0;
        for (int gx = std::max(0, cx - 1); gx <= std::min(grid.nx - 1, cx + 1); ++gx) {
            const int column = gx * grid.ny;
            const std::int32_t run = cell_start[column + std::max(0, cy - 1)];
            const std::int32_t run_end = cell_start[column + std::min(grid.ny - 1, cy + 1) + 1];
            std::int32_t s = run;
#if defined(__AVX512F__) && defined(__AVX512VL__)
            // Eight at a time, the kept ones packed to the front.
            const __m512d xi8 = _mm512_set1_pd(xi), yi8 = _mm512_set1_pd(yi), ri8 = _mm512_set1_pd(ri);
            const __m512d skin8 = _mm512_set1_pd(skin_m);
            const __m256i self8 = _mm256_set1_epi32(self);
            for (; s < run_end; s += 8) {
                const auto left = static_cast<unsigned>(run_end - s);
                const auto lanes = static_cast<__mmask8>(left >= 8 ? 0xff : (1u << left) - 1);
                const __m512d dx = _mm512_sub_pd(_mm512_maskz_loadu_pd(lanes, cell_x + s), xi8);
                const __m512d dy = _mm512_sub_pd(_mm512_maskz_loadu_pd(lanes, cell_y + s), yi8);
                const __m512d cutoff =
                    _mm512_add_pd(_mm512_add_pd(ri8, _mm512_maskz_loadu_pd(lanes, cell_r + s)), skin8);
                const __m512d dist_sq = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
                const __m256i j = _mm256_maskz_loadu_epi32(lanes, cell_discs + s);
                const __mmask8 keep =
                    _mm512_mask_cmp_pd_mask(lanes, dist_sq, _mm512_mul_pd(cutoff, cutoff), _CMP_LT_OQ) &
                    _mm256_cmpgt_epi32_mask(j, self8);
                _mm256_storeu_si256(reinterpret_cast<__m256i*>(candidates + found),
                                    _mm256_maskz_compress_epi32(keep, j));
                found += static_cast<std::size_t>(__builtin_popcount(keep));
            }
#endif
            for (; s < run_end; ++s) {
                const std::int32_t j = cell_discs[s];
                const double dx = cell_x[s] - xi, dy = cell_y[s] - yi;
                const double cutoff = ri + cell_r[s] + skin_m;
                candidates[found] = j;
                found += static_cast<std::size_t>((j > self) & (dx * dx + dy * dy < cutoff * cutoff));
            }
        }
        out.first_of_disc[i - first] = out.pairs.size();
        // By j (a handful: insertion).
        for (std::size_t a = 1; a < found; ++a) {
            const std::int32_t j = candidates[a];
            std::size_t b = a;
            for (; b > 0 && candidates[b - 1] > j; --b) candidates[b] = candidates[b - 1];
            candidates[b] = j;
        }
        for (std::size_t a = 0; a < found; ++a) {
            const std::int32_t j = candidates[a];
            PairEntry entry{static_cast<std::int32_t>(i), j, -1};
            double es_N = 0.0;
            while (old < pairs_.size() && (pairs_[old].i < entry.i || (pairs_[old].i == entry.i && pairs_[old].j < j)))
                ++old;
            if (old < pairs_.size() && pairs_[old].i == entry.i && pairs_[old].j == j) {
                entry.bond = pairs_[old].bond;
                es_N = es_N_[old];
            }
            const double dx = x[j] - xi, dy = y[j] - yi, active_cutoff = ri + r[j] + active_skin_m;
            const bool intact = bonds.intact(entry.bond);
            const bool active = may_act(intact, es_N, dx, dy, active_cutoff);
            out.pairs.push_back(entry);
            out.es_N.push_back(es_N);
            out.intact_flag.push_back(intact);
            out.active_flag.push_back(active);
            out.active += active;
        }
    }
    out.first_of_disc[end - first] = out.pairs.size();
}

}  // namespace soilbin::reference
