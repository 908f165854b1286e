#include "engines/box2d/disc_pair_list.hpp"

#include <algorithm>

namespace soilbin::box2d {

namespace {
bool before(const DiscPairList::Pair& a, const DiscPairList::Pair& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; }
}  // namespace

void DiscPairList::reset(std::size_t discs, std::vector<Pair> pairs) {
    discs_ = discs;
    i_.clear(), j_.clear(), bond_.clear(), es_.clear();
    for (const Pair& p : pairs) {
        i_.push_back(p.i), j_.push_back(p.j), bond_.push_back(p.bond), es_.push_back(p.es_N);
    }
    index();
}

bool DiscPairList::holds(std::int32_t i, std::int32_t j) const {
    const auto begin = j_.begin() + static_cast<std::ptrdiff_t>(first_pair_[static_cast<std::size_t>(i)]);
    const auto end = j_.begin() + static_cast<std::ptrdiff_t>(first_pair_[static_cast<std::size_t>(i) + 1]);
    return std::binary_search(begin, end, j);
}

bool DiscPairList::update(const std::vector<std::uint8_t>& keep, std::vector<Pair>& added,
                          const std::function<std::int32_t(std::int32_t, std::int32_t)>& bond_of) {
    const bool drops = std::find(keep.begin(), keep.end(), std::uint8_t{0}) != keep.end();
    if (!drops && added.empty()) return false;
    std::sort(added.begin(), added.end(), before);
    added.erase(
        std::unique(added.begin(), added.end(), [](const Pair& a, const Pair& b) { return a.i == b.i && a.j == b.j; }),
        added.end());

    // A merge of the kept pairs and the added ones, both in (i, j) order.
    std::vector<std::int32_t> i, j, bond;
    std::vector<double> es;
    const std::size_t room = i_.size() + added.size();
    i.reserve(room), j.reserve(room), bond.reserve(room), es.reserve(room);
    std::size_t a = 0;
    const auto take_added_before = [&](std::int32_t pi, std::int32_t pj) {
        for (; a < added.size() && before(added[a], Pair{pi, pj, 0, 0.0}); ++a) {
            i.push_back(added[a].i), j.push_back(added[a].j), bond.push_back(bond_of(added[a].i, added[a].j));
            es.push_back(0.0);
        }
    };
    for (std::size_t p = 0; p < i_.size(); ++p) {
        if (!keep[p]) continue;
        take_added_before(i_[p], j_[p]);
        i.push_back(i_[p]), j.push_back(j_[p]), bond.push_back(bond_[p]), es.push_back(es_[p]);
    }
    take_added_before(static_cast<std::int32_t>(discs_), 0);
    i_.swap(i), j_.swap(j), bond_.swap(bond), es_.swap(es);
    index();
    return true;
}

void DiscPairList::index() {
    first_pair_.assign(discs_ + 1, 0);
    as_second_first_.assign(discs_ + 1, 0);
    for (std::size_t p = 0; p < i_.size(); ++p) {
        ++first_pair_[static_cast<std::size_t>(i_[p]) + 1];
        ++as_second_first_[static_cast<std::size_t>(j_[p]) + 1];
    }
    for (std::size_t k = 0; k < discs_; ++k) {
        first_pair_[k + 1] += first_pair_[k];
        as_second_first_[k + 1] += as_second_first_[k];
    }
    // Pairs in (i, j) order land in each j's group in ascending i.
    as_second_.resize(i_.size());
    std::vector<std::size_t> next(as_second_first_.begin(), as_second_first_.end() - 1);
    for (std::size_t p = 0; p < i_.size(); ++p)
        as_second_[next[static_cast<std::size_t>(j_[p])]++] = static_cast<std::int32_t>(p);
}

}  // namespace soilbin::box2d
