#include "engines/reference/pair_incidence.hpp"

#include <algorithm>
#include <bit>

#include <omp.h>

#include "engines/reference/resize_with_room.hpp"

namespace soilbin::reference {

void PairIncidence::rebuild(const NeighbourList& list, std::size_t discs, std::size_t block) {
    const std::size_t n = discs, span = list.max_span();
    const std::size_t* first_pair = list.first_pairs();
    const std::int32_t* second = list.second_discs();

    // The ring holds every pair a block's discs take: those of its own discs,
    // and those reaching them from up to max_span discs before.
    std::size_t window = 1;
    for (std::size_t b = 0; b < n; b += block)
        window = std::max(window, first_pair[std::min(n, b + block)] - first_pair[b > span ? b - span : 0]);
    ring_size_ = std::bit_ceil(window);
    const auto slot = [mask = ring_size_ - 1](std::size_t p) { return static_cast<std::int32_t>(p & mask); };

    const std::size_t groups = (n + kLanes - 1) / kLanes, lanes = groups * kLanes;
    for (auto* v : {&lower_, &own_, &filled_}) v->assign(lanes, 0);
    rows_.resize(groups);
    row_start_.resize(groups + 1);
    row_start_[0] = 0;
    const auto no_pair = static_cast<std::int32_t>(ring_size_);  // the zero slot
#pragma omp parallel
    {
        // Each thread lays out a range of groups; the pairs reaching its discs
        // from lower ones start at most max_span discs before its first.
        const auto threads = static_cast<std::size_t>(omp_get_num_threads());
        const auto thread = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t g0 = groups * thread / threads, g1 = groups * (thread + 1) / threads;
        const std::size_t k0 = g0 * kLanes, k1 = std::min(n, g1 * kLanes);
        const std::size_t p0 = first_pair[k0 > span ? k0 - span : 0], p1 = first_pair[k1];
        const auto mine = [&](std::size_t j) { return j >= k0 && j < k1; };
        for (std::size_t p = p0; p < p1; ++p)
            if (const auto j = static_cast<std::size_t>(second[p]); mine(j)) ++lower_[j];
        for (std::size_t k = k0; k < k1; ++k) own_[k] = static_cast<std::int32_t>(first_pair[k + 1] - first_pair[k]);
        for (std::size_t g = g0; g < g1; ++g) {
            std::int32_t rows = 0;
            for (std::size_t k = g * kLanes; k < (g + 1) * kLanes; ++k) rows = std::max(rows, lower_[k] + own_[k]);
            rows_[g] = rows;
            row_start_[g + 1] = static_cast<std::size_t>(rows) * kLanes;
        }
#pragma omp barrier
#pragma omp single
        {
            for (std::size_t g = 0; g < groups; ++g) row_start_[g + 1] += row_start_[g];
            // At least one slot: row_slots() then points into an array even
            // where no disc has a pair (an offset on a null pointer is undefined).
            resize_with_room(row_slots_, std::max<std::size_t>(row_start_[groups], 1));
        }
        std::fill(row_slots_.begin() + static_cast<std::ptrdiff_t>(row_start_[g0]),
                  row_slots_.begin() + static_cast<std::ptrdiff_t>(row_start_[g1]), no_pair);
        const auto at = [&](std::size_t k, std::size_t t) -> std::int32_t& {
            return row_slots_[row_start_[k / kLanes] + t * kLanes + k % kLanes];
        };
        // The list is sorted by the lower disc, so each second disc meets its
        // pairs in its sum's order.
        for (std::size_t p = p0; p < p1; ++p)
            if (const auto j = static_cast<std::size_t>(second[p]); mine(j))
                at(j, static_cast<std::size_t>(filled_[j]++)) = slot(p);
        for (std::size_t k = k0; k < k1; ++k)
            for (std::size_t q = 0; q < static_cast<std::size_t>(own_[k]); ++q)
                at(k, static_cast<std::size_t>(lower_[k]) + q) = slot(first_pair[k] + q);
    }
}

}  // namespace soilbin::reference
