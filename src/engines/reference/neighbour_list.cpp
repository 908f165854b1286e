#include "engines/reference/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

namespace soilbin::reference {

bool NeighbourList::update(const Discs& discs, bool force) {
    if (force || discs.size() != x_at_build_.size() || moved_too_far(discs)) {
        rebuild(discs);
        return true;
    }
    return false;
}

bool NeighbourList::moved_too_far(const Discs& d) const {
    const double limit_sq = 0.25 * skin_m_ * skin_m_;
    for (std::size_t k = 0; k < d.size(); ++k) {
        const double dx = d.x_m[k] - x_at_build_[k], dy = d.y_m[k] - y_at_build_[k];
        if (dx * dx + dy * dy > limit_sq) return true;
    }
    return false;
}

void NeighbourList::rebuild(const Discs& d) {
    ++builds_;
    const std::size_t n = d.size();
    x_at_build_ = d.x_m;
    y_at_build_ = d.y_m;
    scratch_.clear();
    scratch_es_N_.clear();
    if (n == 0) {
        pairs_.swap(scratch_);
        es_N_.swap(scratch_es_N_);
        build_incidence(0);
        return;
    }

    // Cell grid over the discs' bounding box, cells no smaller than the cutoff.
    const double r_max = *std::max_element(d.r_m.begin(), d.r_m.end());
    const double cell = 2.0 * r_max + skin_m_;
    const auto [x_lo, x_hi] = std::minmax_element(d.x_m.begin(), d.x_m.end());
    const auto [y_lo, y_hi] = std::minmax_element(d.y_m.begin(), d.y_m.end());
    const int nx = std::max(1, static_cast<int>((*x_hi - *x_lo) / cell) + 1);
    const int ny = std::max(1, static_cast<int>((*y_hi - *y_lo) / cell) + 1);
    auto cell_of = [&](std::size_t k, int& cx, int& cy) {
        cx = std::min(nx - 1, static_cast<int>((d.x_m[k] - *x_lo) / cell));
        cy = std::min(ny - 1, static_cast<int>((d.y_m[k] - *y_lo) / cell));
    };

    // Counting sort of discs into cells.
    cell_start_.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
    std::vector<std::int32_t> cell_index(n);
    for (std::size_t k = 0; k < n; ++k) {
        int cx, cy;
        cell_of(k, cx, cy);
        cell_index[k] = cy * nx + cx;
        ++cell_start_[cell_index[k] + 1];
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
    cell_discs_.resize(n);
    std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t k = 0; k < n; ++k) cell_discs_[fill[cell_index[k]]++] = static_cast<std::int32_t>(k);

    // Pairs sorted by (i, j): for each i, its partners j > i in ascending order.
    std::size_t old = 0;  // cursor into the previous list, sorted the same way
    for (std::size_t i = 0; i < n; ++i) {
        int cx, cy;
        cell_of(i, cx, cy);
        candidates_.clear();
        for (int gy = std::max(0, cy - 1); gy <= std::min(ny - 1, cy + 1); ++gy) {
            for (int gx = std::max(0, cx - 1); gx <= std::min(nx - 1, cx + 1); ++gx) {
                const int c = gy * nx + gx;
                for (std::int32_t s = cell_start_[c]; s < cell_start_[c + 1]; ++s) {
                    const std::int32_t j = cell_discs_[s];
                    if (j <= static_cast<std::int32_t>(i)) continue;
                    const double dx = d.x_m[j] - d.x_m[i], dy = d.y_m[j] - d.y_m[i];
                    const double cutoff = d.r_m[i] + d.r_m[j] + skin_m_;
                    if (dx * dx + dy * dy < cutoff * cutoff) candidates_.push_back(j);
                }
            }
        }
        std::sort(candidates_.begin(), candidates_.end());
        for (const std::int32_t j : candidates_) {
            PairEntry entry{static_cast<std::int32_t>(i), j, -1};
            double es_N = 0.0;
            // Carry the history of a pair that was already listed.
            while (old < pairs_.size() &&
                   (pairs_[old].i < entry.i || (pairs_[old].i == entry.i && pairs_[old].j < j)))
                ++old;
            if (old < pairs_.size() && pairs_[old].i == entry.i && pairs_[old].j == j) {
                entry.bond = pairs_[old].bond;
                es_N = es_N_[old];
            }
            scratch_.push_back(entry);
            scratch_es_N_.push_back(es_N);
        }
    }
    pairs_.swap(scratch_);
    es_N_.swap(scratch_es_N_);
    build_incidence(n);
}

void NeighbourList::build_incidence(std::size_t n) {
    first_disc_.resize(pairs_.size());
    second_disc_.resize(pairs_.size());
    for (std::size_t p = 0; p < pairs_.size(); ++p) first_disc_[p] = pairs_[p].i, second_disc_[p] = pairs_[p].j;
    // Counting sort: for each disc, first the pairs where it is j (in
    // ascending i, as the pair list is sorted by i), then those where it is i.
    incidence_start_.assign(n + 1, 0);
    first_pair_.assign(n + 1, 0);
    for (const PairEntry& p : pairs_) ++first_pair_[p.i + 1];
    for (std::size_t k = 1; k <= n; ++k) first_pair_[k] += first_pair_[k - 1];
    std::vector<std::int32_t>& as_j = fill_;
    as_j.assign(n, 0);
    for (const PairEntry& p : pairs_) {
        ++incidence_start_[p.i + 1];
        ++incidence_start_[p.j + 1];
        ++as_j[p.j];
    }
    for (std::size_t k = 1; k <= n; ++k) incidence_start_[k] += incidence_start_[k - 1];
    incidence_.resize(2 * pairs_.size());
    // as_j becomes the next free slot for k's "as j" entries; the "as i" ones follow them.
    std::vector<std::int32_t> next_as_i(n);
    for (std::size_t k = 0; k < n; ++k) {
        next_as_i[k] = incidence_start_[k] + as_j[k];
        as_j[k] = incidence_start_[k];
    }
    for (std::size_t p = 0; p < pairs_.size(); ++p) {
        const auto e = static_cast<std::int32_t>(p << 1);
        incidence_[as_j[pairs_[p].j]++] = e | 1;
        incidence_[next_as_i[pairs_[p].i]++] = e;
    }
}

}  // namespace soilbin::reference
