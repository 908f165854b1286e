#include "engines/reference/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "engines/reference/resize_with_room.hpp"

namespace soilbin::reference {

bool NeighbourList::update(const Discs& discs, bool force, double worst_move_sq_m2) {
    const bool due = force || discs.size() != x_at_build_.size() ||
                     (worst_move_sq_m2 < 0.0 ? moved_too_far(discs) : worst_move_sq_m2 > rebuild_move_sq_m2());
    if (due) rebuild(discs);
    return due;
}

bool NeighbourList::moved_too_far(const Discs& d) const {
    const double limit_sq = rebuild_move_sq_m2();
    const double *x = d.x_m.data(), *y = d.y_m.data(), *x0 = x_at_build_.data(), *y0 = y_at_build_.data();
    double worst_sq = 0.0;  // the largest squared move, found without an early exit so that it runs several discs at once
#pragma omp simd reduction(max : worst_sq)
    for (std::size_t k = 0; k < d.size(); ++k) {
        const double dx = x[k] - x0[k], dy = y[k] - y0[k];
        worst_sq = std::max(worst_sq, dx * dx + dy * dy);
    }
    return worst_sq > limit_sq;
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

void NeighbourList::rebuild(const Discs& d) {
    ++builds_;
    const std::size_t n = d.size();
    x_at_build_ = d.x_m;
    y_at_build_ = d.y_m;
    if (n == 0) {
        pairs_.clear();
        es_N_.clear();
        first_disc_.clear();
        second_disc_.clear();
        first_pair_.assign(1, 0);
        max_span_ = 0;
        r_max_m_ = 0.0;
        return;
    }

    r_max_m_ = *std::max_element(d.r_m.begin(), d.r_m.end());
    const auto [x_lo, x_hi] = std::minmax_element(d.x_m.begin(), d.x_m.end());
    const auto [y_lo, y_hi] = std::minmax_element(d.y_m.begin(), d.y_m.end());
    Grid grid{*x_lo, *y_lo, 2.0 * r_max_m_ + skin_m_, 1, 1};
    grid.nx = std::max(1, static_cast<int>((*x_hi - *x_lo) / grid.cell) + 1);
    grid.ny = std::max(1, static_cast<int>((*y_hi - *y_lo) / grid.cell) + 1);

    // Counting sort of discs into cells.
    cell_start_.assign(static_cast<std::size_t>(grid.nx) * grid.ny + 1, 0);
    cell_index_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        int cx, cy;
        grid.cell_of(d, k, cx, cy);
        cell_index_[k] = cy * grid.nx + cx;
        ++cell_start_[cell_index_[k] + 1];
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
    cell_discs_.resize(n);
    fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t k = 0; k < n; ++k) cell_discs_[fill_[cell_index_[k]]++] = static_cast<std::int32_t>(k);

    // Each thread lists the pairs of a range of first discs; the ranges, one
    // after the other, are the list sorted by (i, j) whatever the threads.
    // Then each copies its part into place and indexes it.
    found_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    std::vector<std::size_t>& offsets = part_offsets_;
#pragma omp parallel
    {
        const auto threads = static_cast<std::size_t>(omp_get_num_threads());
        const auto thread = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t first = n * thread / threads, end = n * (thread + 1) / threads;
        FoundPairs& mine = found_[thread];
        find_pairs(d, grid, first, end, mine);
#pragma omp barrier
#pragma omp single
        {
            offsets.assign(threads + 1, 0);
            for (std::size_t t = 0; t < threads; ++t) offsets[t + 1] = offsets[t] + found_[t].pairs.size();
            const std::size_t total = offsets[threads];
            resize_with_room(scratch_, total);
            resize_with_room(scratch_es_N_, total);
            resize_with_room(first_disc_, total);
            resize_with_room(second_disc_, total);
            first_pair_.resize(n + 1);
            first_pair_[n] = total;
        }
        std::size_t p = offsets[thread];
        mine.max_span = 0;
        for (std::size_t i = first, q = 0; i < end; ++i) {
            first_pair_[i] = p;
            for (; q < mine.pairs.size() && static_cast<std::size_t>(mine.pairs[q].i) == i; ++q, ++p) {
                const PairEntry& e = mine.pairs[q];
                scratch_[p] = e;
                scratch_es_N_[p] = mine.es_N[q];
                first_disc_[p] = e.i, second_disc_[p] = e.j;
                mine.max_span = std::max(mine.max_span, static_cast<std::size_t>(e.j - e.i));
            }
        }
    }
    pairs_.swap(scratch_);
    es_N_.swap(scratch_es_N_);
    max_span_ = 0;
    for (std::size_t t = 0; t + 1 < offsets.size(); ++t) max_span_ = std::max(max_span_, found_[t].max_span);
}

// The pairs whose first disc is in [first, end), sorted by (i, j), each with
// the history it had in the previous list.
void NeighbourList::find_pairs(const Discs& d, const Grid& grid, std::size_t first, std::size_t end,
                               FoundPairs& out) const {
    out.pairs.clear();
    out.es_N.clear();
    // Cursor into the previous list, sorted the same way.
    std::size_t old = static_cast<std::size_t>(
        std::lower_bound(pairs_.begin(), pairs_.end(), static_cast<std::int32_t>(first),
                         [](const PairEntry& p, std::int32_t i) { return p.i < i; }) -
        pairs_.begin());
    const double *x = d.x_m.data(), *y = d.y_m.data(), *r = d.r_m.data();
    const std::int32_t *cell_start = cell_start_.data(), *cell_discs = cell_discs_.data();
    const double skin_m = skin_m_;
    for (std::size_t i = first; i < end; ++i) {
        int cx, cy;
        grid.cell_of(d, i, cx, cy);
        out.candidates.clear();
        const auto self = static_cast<std::int32_t>(i);
        for (int gy = std::max(0, cy - 1); gy <= std::min(grid.ny - 1, cy + 1); ++gy) {
            for (int gx = std::max(0, cx - 1); gx <= std::min(grid.nx - 1, cx + 1); ++gx) {
                const int c = gy * grid.nx + gx;
                // A cell lists its discs in ascending order: those above i are at its end.
                for (std::int32_t s = cell_start[c + 1]; s-- > cell_start[c] && cell_discs[s] > self;) {
                    const std::int32_t j = cell_discs[s];
                    const double dx = x[j] - x[i], dy = y[j] - y[i];
                    const double cutoff = r[i] + r[j] + skin_m;
                    if (dx * dx + dy * dy < cutoff * cutoff) out.candidates.push_back(j);
                }
            }
        }
        std::sort(out.candidates.begin(), out.candidates.end());
        for (const std::int32_t j : out.candidates) {
            PairEntry entry{static_cast<std::int32_t>(i), j, -1};
            double es_N = 0.0;
            while (old < pairs_.size() &&
                   (pairs_[old].i < entry.i || (pairs_[old].i == entry.i && pairs_[old].j < j)))
                ++old;
            if (old < pairs_.size() && pairs_[old].i == entry.i && pairs_[old].j == j) {
                entry.bond = pairs_[old].bond;
                es_N = es_N_[old];
            }
            out.pairs.push_back(entry);
            out.es_N.push_back(es_N);
        }
    }
}

}  // namespace soilbin::reference
