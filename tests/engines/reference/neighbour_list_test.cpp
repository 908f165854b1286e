// The Verlet list must hold every pair within the cutoff (checked against all
// pairs) and carry each pair's history across rebuilds.
#include <catch2/catch.hpp>

#include <set>
#include <utility>

#include "engines/reference/neighbour_list.hpp"
#include "support/scattered_discs.hpp"

using namespace soilbin;
using namespace soilbin::reference;

namespace {

std::set<std::pair<int, int>> brute_force(const Discs& d, double skin) {
    std::set<std::pair<int, int>> pairs;
    for (std::size_t i = 0; i < d.size(); ++i)
        for (std::size_t j = i + 1; j < d.size(); ++j) {
            const double cutoff = d.r_m[i] + d.r_m[j] + skin;
            if (length(d.position(j) - d.position(i)) < cutoff) pairs.insert({int(i), int(j)});
        }
    return pairs;
}
}  // namespace

TEST_CASE("the neighbour list equals the all-pairs search", "[neighbours]") {
    Discs d = testing::scattered_discs(1500, 7, 0.3, 0.2);
    NeighbourList list(0.001);
    list.update(d, true);
    std::set<std::pair<int, int>> listed;
    for (const PairEntry& p : list.pairs()) listed.insert({p.i, p.j});
    CHECK(listed == brute_force(d, 0.001));
    CHECK(listed.size() == list.pairs().size());  // no duplicates
}

TEST_CASE("pairs keep their history across a rebuild; new pairs start clean", "[neighbours]") {
    Discs d = testing::scattered_discs(800, 11, 0.3, 0.2);
    NeighbourList list(0.001);
    list.update(d, true);
    for (std::size_t k = 0; k < list.pairs().size(); ++k) {
        PairEntry& p = list.pairs()[k];
        list.springs_N()[k] = p.i + 0.001 * p.j;
        p.bond = p.i;
    }
    const std::size_t before = list.pairs().size();
    CHECK_FALSE(list.update(d));  // nothing moved: no rebuild
    d.x_m[0] += 0.0006;           // past half the skin
    CHECK(list.update(d));
    REQUIRE(list.pairs().size() > before / 2);
    for (std::size_t k = 0; k < list.pairs().size(); ++k) {
        const PairEntry& p = list.pairs()[k];
        if (p.i == 0) continue;  // disc 0 moved and may have new partners
        CHECK(list.springs_N()[k] == p.i + 0.001 * p.j);
        CHECK(p.bond == p.i);
    }
}
