#include "engines/reference/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#if defined(__AVX512F__)
#include "engines/reference/transpose8.hpp"  // immintrin.h, its GCC warnings silenced
#endif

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
    // The discs' places and radii in the same order, so that the search reads them in a row.
    for (auto* v : {&cell_x_, &cell_y_, &cell_r_}) v->resize(n);
    for (std::size_t s = 0; s < n; ++s) {
        const auto k = static_cast<std::size_t>(cell_discs_[s]);
        cell_x_[s] = d.x_m[k], cell_y_[s] = d.y_m[k], cell_r_[s] = d.r_m[k];
    }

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
    std::size_t most_in_cells = 0;  // candidates' room: the discs of any nine cells, and a vector's spare
    for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c)
        most_in_cells = std::max(most_in_cells, static_cast<std::size_t>(cell_start[c + 1] - cell_start[c]));
    out.candidates.resize(9 * most_in_cells + 8);
    std::int32_t* candidates = out.candidates.data();
    const double *cell_x = cell_x_.data(), *cell_y = cell_y_.data(), *cell_r = cell_r_.data();
    for (std::size_t i = first; i < end; ++i) {
        int cx, cy;
        grid.cell_of(d, i, cx, cy);
        const auto self = static_cast<std::int32_t>(i);
        const double xi = x[i], yi = y[i], ri = r[i];
        // The three cells of a row of the grid are one run of the cell
        // order; every disc of the three runs is tested, without a branch.
        std::size_t found = 0;
        for (int gy = std::max(0, cy - 1); gy <= std::min(grid.ny - 1, cy + 1); ++gy) {
            const int row = gy * grid.nx;
            const std::int32_t run = cell_start[row + std::max(0, cx - 1)];
            const std::int32_t run_end = cell_start[row + std::min(grid.nx - 1, cx + 1) + 1];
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
                const __m512d cutoff = _mm512_add_pd(_mm512_add_pd(ri8, _mm512_maskz_loadu_pd(lanes, cell_r + s)), skin8);
                const __m512d dist_sq = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
                const __m256i j = _mm256_maskz_loadu_epi32(lanes, cell_discs + s);
                const __mmask8 keep = _mm512_mask_cmp_pd_mask(lanes, dist_sq, _mm512_mul_pd(cutoff, cutoff), _CMP_LT_OQ) &
                                      _mm256_cmpgt_epi32_mask(j, self8);
                _mm256_storeu_si256(reinterpret_cast<__m256i*>(candidates + found), _mm256_maskz_compress_epi32(keep, j));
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
