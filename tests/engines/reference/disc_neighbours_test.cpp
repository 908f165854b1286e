// The per-disc view of the pair list must hold every listed pair twice, once
// with each of its discs, in ascending order of the other disc (the order of
// a disc's sum), with its spring and intact flag; padding must add nothing;
// and the springs must go back to the right pairs.
#include <catch2/catch.hpp>

#include <map>
#include <utility>

#include "engines/reference/disc_neighbours.hpp"

using namespace soilbin;
using namespace soilbin::reference;

namespace {
// Discs scattered in a small box, so that some have many neighbours and some
// none, and the last group is not full.
Discs scattered_discs(int n, std::uint64_t seed) {
    Discs d;
    std::uint64_t state = seed;
    auto uniform = [&state] {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) * 0x1.0p-53;
    };
    for (int k = 0; k < n; ++k) d.add({0.12 * uniform(), 0.08 * uniform()}, uniform() < 0.5 ? 0.004 : 0.0035, 0.02, 0);
    return d;
}
}  // namespace

TEST_CASE("every listed pair is seen from both its discs, in each disc's sum order", "[neighbours]") {
    const Discs d = scattered_discs(203, 5);  // 203 = 12 groups of 16 and 11
    NeighbourList list(0.002);
    list.update(d, true);
    std::vector<std::int32_t> intact(list.pairs().size());
    for (std::size_t p = 0; p < list.pairs().size(); ++p) {
        intact[p] = static_cast<std::int32_t>(p % 3 != 0);
        list.springs_N()[p] = 1.0 + static_cast<double>(p);
    }
    DiscNeighbours view;
    view.build(list, intact, d);
    REQUIRE(view.groups() == 13);

    std::map<std::pair<std::size_t, int>, int> seen;  // (pair, role) -> times
    std::size_t padding = 0;
    for (std::size_t g = 0; g < view.groups(); ++g)
        for (std::size_t l = 0; l < DiscNeighbours::kLanes; ++l) {
            const std::size_t k = g * DiscNeighbours::kLanes + l;
            std::int32_t previous_other = -1;
            bool padded = false;
            for (std::size_t s = 0; s < view.slots(g); ++s) {
                const std::size_t e = view.first_entry(g) + s * DiscNeighbours::kLanes + l;
                if (view.role()[e] == DiscNeighbours::kPadding) {
                    padded = true;
                    ++padding;
                    CHECK(view.springs_N()[e] == 0.0);
                    CHECK(view.intact()[e] == 0);
                    CHECK(view.other()[e] >= 0);
                    CHECK(static_cast<std::size_t>(view.other()[e]) < d.size());
                    continue;
                }
                REQUIRE(k < d.size());
                CHECK_FALSE(padded);  // padding only after the disc's pairs
                const auto p = static_cast<std::size_t>(view.pair()[e]);
                const PairEntry& pair = list.pairs()[p];
                const bool first = view.role()[e] == DiscNeighbours::kFirst;
                CHECK(static_cast<std::size_t>(first ? pair.i : pair.j) == k);
                CHECK(view.other()[e] == (first ? pair.j : pair.i));
                CHECK(view.other()[e] > previous_other);  // ascending order of the other disc
                previous_other = view.other()[e];
                CHECK(view.other_r_m()[e] == d.r_m[static_cast<std::size_t>(view.other()[e])]);
                CHECK(view.springs_N()[e] == list.springs_N()[p]);
                CHECK(view.intact()[e] == intact[p]);
                ++seen[{p, view.role()[e]}];
            }
        }
    CHECK(seen.size() == 2 * list.pairs().size());
    for (const auto& [key, times] : seen) CHECK(times == 1);
    CHECK(padding > 0);
}

TEST_CASE("the springs go back to the list from each pair's first disc", "[neighbours]") {
    const Discs d = scattered_discs(120, 9);
    NeighbourList list(0.002);
    list.update(d, true);
    std::vector<std::int32_t> intact(list.pairs().size(), 1);
    DiscNeighbours view;
    view.build(list, intact, d);
    // As a step would leave them: the pair's two copies equal; a value of the
    // second disc's copy that differed would not be the one written back.
    for (std::size_t e = 0; e < view.first_entry(view.groups()); ++e) {
        if (view.role()[e] == DiscNeighbours::kPadding) continue;
        const double value = 0.5 * view.pair()[e];
        view.springs_N()[e] = view.role()[e] == DiscNeighbours::kFirst ? value : -1.0;
    }
    view.write_back_springs(list);
    for (std::size_t p = 0; p < list.pairs().size(); ++p) CHECK(list.springs_N()[p] == 0.5 * static_cast<double>(p));
}
