// Each disc sums its own pairs, in the order PairIncidence lays them out
// (engines/reference/pair_incidence.hpp). That order must be the plain serial
// loop's: the pairs with lower discs by the lower disc, then the disc's own by
// the other disc; every listed pair must appear once for each of its discs,
// on the right side; padding must name the ring's zero slot; and the ring must
// hold every pair a block's discs reach.
#include <catch2/catch.hpp>

#include <utility>

#include "engines/reference/pair_incidence.hpp"
#include "support/scattered_discs.hpp"

using namespace soilbin;
using namespace soilbin::reference;

TEST_CASE("each disc's pairs are laid out in its sum's order, on the right side, padded with the zero slot",
          "[reference]") {
    const Discs d = testing::scattered_discs(501, 3, 0.2, 0.1);  // not a whole number of groups
    NeighbourList list(0.0035);
    list.update(d, true);
    const std::size_t block = 64;
    PairIncidence incidence;
    incidence.rebuild(list, d.size(), block);

    const std::size_t ring = incidence.ring_size();
    REQUIRE((ring & (ring - 1)) == 0);
    // Every pair whose first disc is in a block, or up to max_span discs before it, fits the ring at once.
    for (std::size_t b = 0; b < d.size(); b += block) {
        const std::size_t lo = b > list.max_span() ? b - list.max_span() : 0;
        CHECK(list.first_pair(std::min(d.size(), b + block)) - list.first_pair(lo) <= ring);
    }

    // What each disc's sum must take: its pairs with lower discs, then its own, as (slot, second disc?).
    const auto slot = [&](std::size_t p) { return p % ring; };
    std::vector<std::vector<std::pair<std::size_t, bool>>> expected(d.size());
    for (std::size_t p = 0; p < list.pairs().size(); ++p)
        expected[static_cast<std::size_t>(list.pairs()[p].j)].push_back({slot(p), true});
    for (std::size_t k = 0; k < d.size(); ++k)
        for (std::size_t p = list.first_pair(k); p < list.first_pair(k + 1); ++p)
            expected[k].push_back({slot(p), false});

    REQUIRE(incidence.groups() == (d.size() + 7) / 8);
    std::size_t listed = 0;
    for (std::size_t k = 0; k < d.size(); ++k) {
        INFO("disc " << k);
        std::vector<std::pair<std::size_t, bool>> got;
        incidence.for_each_pair(k, [&](std::size_t s, bool second) { got.push_back({s, second}); });
        CHECK(got == expected[k]);
        listed += got.size();
        // The group's rows hold its longest list, each disc's padded with the zero slot.
        const std::size_t g = k / PairIncidence::kLanes, lane = k % PairIncidence::kLanes;
        CHECK(got.size() <= incidence.rows(g));
        for (std::size_t t = got.size(); t < incidence.rows(g); ++t)
            CHECK(incidence.row_slots(g)[t * PairIncidence::kLanes + lane] == static_cast<std::int32_t>(ring));
    }
    CHECK(listed == 2 * list.pairs().size());
    // Past the last disc, the last group's lanes are padding only.
    const std::size_t last = incidence.groups() - 1;
    for (std::size_t k = d.size(); k < incidence.groups() * PairIncidence::kLanes; ++k)
        for (std::size_t t = 0; t < incidence.rows(last); ++t)
            CHECK(incidence.row_slots(last)[t * PairIncidence::kLanes + k % PairIncidence::kLanes] ==
                  static_cast<std::int32_t>(ring));
}
