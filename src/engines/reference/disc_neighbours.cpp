#include "engines/reference/disc_neighbours.hpp"

#include <algorithm>

namespace soilbin::reference {

void DiscNeighbours::build(const NeighbourList& list, const std::vector<std::int32_t>& intact, const Discs& d) {
    const std::vector<PairEntry>& pairs = list.pairs();
    const std::size_t n = d.size();
    // Each disc's pairs, coded pair * 2 + (1 where the disc is the first):
    // those with lower discs first, then its own. The list is sorted by first
    // disc, then second, so both parts come out in ascending order of the other disc.
    first_incident_.assign(n + 1, 0);
    for (const PairEntry& pair : pairs) ++first_incident_[pair.i + 1], ++first_incident_[pair.j + 1];
    for (std::size_t k = 0; k < n; ++k) first_incident_[k + 1] += first_incident_[k];
    fill_.assign(first_incident_.begin(), first_incident_.end() - 1);
    incident_.resize(first_incident_[n]);
    for (std::size_t p = 0; p < pairs.size(); ++p) incident_[fill_[pairs[p].j]++] = static_cast<std::int32_t>(p << 1);
    for (std::size_t p = 0; p < pairs.size(); ++p) incident_[fill_[pairs[p].i]++] = static_cast<std::int32_t>(p << 1 | 1);

    const std::size_t groups = (n + kLanes - 1) / kLanes;
    group_entry_.assign(groups + 1, 0);
    for (std::size_t g = 0; g < groups; ++g) {
        std::size_t busiest = 0;
        for (std::size_t k = g * kLanes; k < std::min(n, (g + 1) * kLanes); ++k)
            busiest = std::max(busiest, first_incident_[k + 1] - first_incident_[k]);
        group_entry_[g + 1] = group_entry_[g] + busiest * kLanes;
    }
    const std::size_t entries = group_entry_[groups];
    for (auto* v : {&other_, &role_, &pair_, &intact_}) v->resize(entries);
    for (auto* v : {&other_r_m_, &es_N_}) v->resize(entries);
    const std::vector<double>& es = list.springs_N();
    const auto signed_groups = static_cast<std::ptrdiff_t>(groups);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t g = 0; g < signed_groups; ++g) {
        const std::size_t first = group_entry_[g], slots = (group_entry_[g + 1] - first) / kLanes;
        for (std::size_t l = 0; l < kLanes; ++l) {
            const std::size_t k = static_cast<std::size_t>(g) * kLanes + l;
            const std::size_t count = k < n ? first_incident_[k + 1] - first_incident_[k] : 0;
            for (std::size_t s = 0; s < slots; ++s) {
                const std::size_t e = first + s * kLanes + l;
                if (s >= count) {  // padding: names a real disc, adds nothing
                    other_[e] = static_cast<std::int32_t>(std::min(k, n - 1));
                    other_r_m_[e] = d.r_m[static_cast<std::size_t>(other_[e])];
                    role_[e] = kPadding;
                    pair_[e] = -1;
                    intact_[e] = 0;
                    es_N_[e] = 0.0;
                    continue;
                }
                const std::int32_t code = incident_[first_incident_[k] + s];
                const auto p = static_cast<std::size_t>(code >> 1);
                const bool first_disc = (code & 1) != 0;
                other_[e] = first_disc ? pairs[p].j : pairs[p].i;
                other_r_m_[e] = d.r_m[static_cast<std::size_t>(other_[e])];
                role_[e] = first_disc ? kFirst : kSecond;
                pair_[e] = static_cast<std::int32_t>(p);
                intact_[e] = intact[p] != 0 ? 1 : 0;
                es_N_[e] = es[p];
            }
        }
    }
}

void DiscNeighbours::write_back_springs(NeighbourList& list) const {
    std::vector<double>& es = list.springs_N();
    for (std::size_t e = 0; e < role_.size(); ++e)
        if (role_[e] == kFirst) es[static_cast<std::size_t>(pair_[e])] = es_N_[e];
}

}  // namespace soilbin::reference
