#include "engines/reference/disc_neighbours.hpp"

#include <algorithm>

#include "engines/reference/resize_with_room.hpp"

namespace soilbin::reference {

void DiscNeighbours::build(const NeighbourList& list, const std::vector<std::int32_t>& intact, const Discs& d) {
    const std::vector<PairEntry>& pairs = list.pairs();
    const std::size_t n = d.size();
    // A disc's pairs with lower discs, by the list's order, which is
    // ascending in the lower disc; its own pairs are already together in
    // the list, in ascending order of the other disc.
    resize_with_room(first_lower_, n + 1);
    std::fill(first_lower_.begin(), first_lower_.end(), 0);
    for (const PairEntry& pair : pairs) ++first_lower_[pair.j + 1];
    for (std::size_t k = 0; k < n; ++k) first_lower_[k + 1] += first_lower_[k];
    fill_.assign(first_lower_.begin(), first_lower_.end() - 1);
    resize_with_room(lower_, pairs.size());
    for (std::size_t p = 0; p < pairs.size(); ++p) lower_[fill_[pairs[p].j]++] = static_cast<std::int32_t>(p);
    const auto lower_count = [&](std::size_t k) { return first_lower_[k + 1] - first_lower_[k]; };
    const auto pair_count = [&](std::size_t k) { return lower_count(k) + list.first_pair(k + 1) - list.first_pair(k); };

    const std::size_t groups = (n + kLanes - 1) / kLanes;
    group_entry_.assign(groups + 1, 0);
    for (std::size_t g = 0; g < groups; ++g) {
        std::size_t busiest = 0;
        for (std::size_t k = g * kLanes; k < std::min(n, (g + 1) * kLanes); ++k) busiest = std::max(busiest, pair_count(k));
        group_entry_[g + 1] = group_entry_[g] + busiest * kLanes;
    }
    const std::size_t entries = group_entry_[groups];
    for (auto* v : {&other_, &role_, &pair_, &intact_}) resize_with_room(*v, entries);
    for (auto* v : {&other_r_m_, &es_N_}) resize_with_room(*v, entries);
    const std::vector<double>& es = list.springs_N();
    const auto signed_groups = static_cast<std::ptrdiff_t>(groups);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t g = 0; g < signed_groups; ++g) {
        const std::size_t slots = (group_entry_[g + 1] - group_entry_[g]) / kLanes;
        for (std::size_t s = 0; s < slots; ++s)
            for (std::size_t l = 0; l < kLanes; ++l) {
                const std::size_t k = static_cast<std::size_t>(g) * kLanes + l;
                const std::size_t e = group_entry_[g] + s * kLanes + l;
                if (k >= n || s >= pair_count(k)) {  // padding: names a real disc, adds nothing
                    other_[e] = static_cast<std::int32_t>(std::min(k, n - 1));
                    role_[e] = kPadding;
                    pair_[e] = -1;
                    intact_[e] = 0;
                    es_N_[e] = 0.0;
                } else {
                    const bool first_disc = s >= lower_count(k);
                    const std::size_t p = first_disc ? list.first_pair(k) + (s - lower_count(k))
                                                     : static_cast<std::size_t>(lower_[first_lower_[k] + s]);
                    other_[e] = first_disc ? pairs[p].j : pairs[p].i;
                    role_[e] = first_disc ? kFirst : kSecond;
                    pair_[e] = static_cast<std::int32_t>(p);
                    intact_[e] = intact[p] != 0 ? 1 : 0;
                    es_N_[e] = es[p];
                }
                other_r_m_[e] = d.r_m[static_cast<std::size_t>(other_[e])];
            }
    }
}

void DiscNeighbours::write_back_springs(NeighbourList& list) const {
    std::vector<double>& es = list.springs_N();
    for (std::size_t e = 0; e < role_.size(); ++e)
        if (role_[e] == kFirst) es[static_cast<std::size_t>(pair_[e])] = es_N_[e];
}

}  // namespace soilbin::reference
