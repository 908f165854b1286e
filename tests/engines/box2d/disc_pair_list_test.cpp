// The hybrid's pair list: an update keeps exactly the kept pairs with their
// springs, adds the new ones with none, stays in (i, j) order, and lists each
// disc's pairs in ascending order of the other disc.
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <utility>

#include "engines/box2d/disc_pair_list.hpp"

using soilbin::box2d::DiscPairList;

namespace {

using Key = std::pair<std::int32_t, std::int32_t>;

std::map<Key, DiscPairList::Pair> contents(const DiscPairList& list) {
    std::map<Key, DiscPairList::Pair> out;
    for (std::size_t p = 0; p < list.size(); ++p)
        out[{list.first()[p], list.second()[p]}] = {list.first()[p], list.second()[p], list.bond()[p],
                                                    list.springs_N()[p]};
    return out;
}

}  // namespace

TEST_CASE("a pair list update keeps, drops and adds pairs and keeps every order", "[box2d][pairs]") {
    constexpr std::int32_t discs = 60;
    std::mt19937 random(7);
    std::uniform_int_distribution<std::int32_t> disc(0, discs - 1);
    const auto random_pair = [&] {
        std::int32_t i = disc(random), j = disc(random);
        while (j == i) j = disc(random);
        return Key{std::min(i, j), std::max(i, j)};
    };
    std::map<Key, DiscPairList::Pair> expected;
    for (int q = 0; q < 150; ++q) {
        const Key k = random_pair();
        expected[k] = {k.first, k.second, q % 3 == 0 ? q : -1, 0.5 + q};
    }
    std::vector<DiscPairList::Pair> start;
    for (const auto& [key, pair] : expected) start.push_back(pair);
    DiscPairList list;
    list.reset(discs, start);
    REQUIRE(contents(list) == expected);
    const auto bond_of = [](std::int32_t i, std::int32_t j) { return (i + j) % 2 == 0 ? 1000 + i : -1; };

    for (int round = 0; round < 20; ++round) {
        std::vector<std::uint8_t> keep(list.size());
        bool drops = false;
        for (std::size_t p = 0; p < list.size(); ++p) {
            keep[p] = random() % 4 != 0;
            if (!keep[p]) expected.erase({list.first()[p], list.second()[p]}), drops = true;
        }
        std::vector<DiscPairList::Pair> added;
        for (int q = 0; q < 30; ++q) {
            const Key k = random_pair();
            if (list.holds(k.first, k.second)) continue;
            added.push_back({k.first, k.second, -1, 0.0});
            if (q % 5 == 0) added.push_back({k.first, k.second, -1, 0.0});  // reported twice
            expected[k] = {k.first, k.second, bond_of(k.first, k.second), 0.0};
        }
        CHECK(list.update(keep, added, bond_of) == (drops || !added.empty()));
        REQUIRE(contents(list) == expected);
        for (std::size_t p = 1; p < list.size(); ++p)
            REQUIRE(Key{list.first()[p - 1], list.second()[p - 1]} < Key{list.first()[p], list.second()[p]});
        // Each disc: its pairs with lower discs ascending, then with higher ones ascending.
        std::size_t seen = 0;
        for (std::size_t k = 0; k < static_cast<std::size_t>(discs); ++k) {
            std::int32_t last = -1;
            for (std::size_t e = list.as_second_begin(k); e < list.as_second_end(k); ++e, ++seen) {
                const auto p = static_cast<std::size_t>(list.pairs_as_second()[e]);
                REQUIRE(list.second()[p] == static_cast<std::int32_t>(k));
                REQUIRE(list.first()[p] > last);
                last = list.first()[p];
            }
            for (std::size_t p = list.as_first_begin(k); p < list.as_first_end(k); ++p) {
                REQUIRE(list.first()[p] == static_cast<std::int32_t>(k));
                REQUIRE(list.second()[p] > last);
                last = list.second()[p];
            }
        }
        REQUIRE(seen == list.size());
        for (const auto& [key, pair] : expected) REQUIRE(list.holds(key.first, key.second));
    }
    std::vector<std::uint8_t> keep_all(list.size(), 1);
    std::vector<DiscPairList::Pair> none;
    CHECK_FALSE(list.update(keep_all, none, bond_of));
}
