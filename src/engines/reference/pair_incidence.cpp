#include "engines/reference/pair_incidence.hpp"

#include <algorithm>
#include <bit>

namespace soilbin::reference {

void PairIncidence::rebuild(const NeighbourList& list, std::size_t discs, std::size_t block) {
    const std::size_t n = discs, span = list.max_span();
    const std::size_t* first_pair = list.first_pairs();
    const std::int32_t* second = list.second_discs();
    const std::size_t pairs = first_pair[n];

    // The ring holds every pair a block's discs take: those of its own discs,
    // and those reaching them from up to max_span discs before.
    std::size_t window = 1;
    for (std::size_t b = 0; b < n; b += block)
        window = std::max(window, first_pair[std::min(n, b + block)] - first_pair[b > span ? b - span : 0]);
    ring_size_ = std::bit_ceil(window);
    const auto slot = [mask = ring_size_ - 1](std::size_t p) { return static_cast<std::int32_t>(p & mask); };

    lower_.assign(n, 0);
    for (std::size_t p = 0; p < pairs; ++p) ++lower_[static_cast<std::size_t>(second[p])];
    const std::size_t groups = (n + kLanes - 1) / kLanes;
    group_start_.assign(groups + 1, 0);
    for (std::size_t g = 0; g < groups; ++g) {
        std::size_t rows = 0;
        for (std::size_t k = g * kLanes; k < std::min(n, (g + 1) * kLanes); ++k)
            rows = std::max(rows, static_cast<std::size_t>(lower_[k]) + first_pair[k + 1] - first_pair[k]);
        group_start_[g + 1] = group_start_[g] + rows * kLanes;
    }
    entries_.assign(group_start_[groups], static_cast<std::int32_t>(ring_size_ << 1));  // the zero slot
    const auto entry = [&](std::size_t k, std::size_t t) -> std::int32_t& {
        return entries_[group_start_[k / kLanes] + t * kLanes + k % kLanes];
    };
    // Pairs with a lower disc: the list is sorted by that disc, so each second
    // disc meets them in its sum's order.
    filled_.assign(n, 0);
    for (std::size_t p = 0; p < pairs; ++p) {
        const auto j = static_cast<std::size_t>(second[p]);
        entry(j, static_cast<std::size_t>(filled_[j]++)) = slot(p) << 1 | 1;
    }
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t p = first_pair[k]; p < first_pair[k + 1]; ++p)
            entry(k, static_cast<std::size_t>(lower_[k]) + (p - first_pair[k])) = slot(p) << 1;
}

}  // namespace soilbin::reference
