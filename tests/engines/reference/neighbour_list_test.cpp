// The Verlet list must hold every pair within the cutoff (checked against all
// pairs) and carry each pair's history across rebuilds; its active pairs must
// hold every pair that can act before the next refresh.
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

std::set<std::pair<int, int>> as_set(const std::vector<PairEntry>& pairs) {
    std::set<std::pair<int, int>> s;
    for (const PairEntry& p : pairs) s.insert({p.i, p.j});
    return s;
}

TEST_CASE("the neighbour list equals the all-pairs search", "[neighbours]") {
    Discs d = testing::scattered_discs(1500, 7, 0.3, 0.2);
    NeighbourList list(0.001);
    list.update(d, true);
    const std::set<std::pair<int, int>> listed = as_set(list.pairs());
    CHECK(listed == brute_force(d, 0.001));
    CHECK(listed.size() == list.pairs().size());  // no duplicates
    CHECK(as_set(list.listed_pairs()) == listed);
}

TEST_CASE("in a loose bed the active pairs are those within the active skin, and a refresh finds them again",
          "[neighbours]") {
    // Strewn discs: the pairs within a distance grow as its square, so with
    // this skin most listed pairs are apart by more than the active skin.
    Discs d = testing::scattered_discs(1500, 7, 1.0, 1.0);
    NeighbourList list(0.005, 0.0002);
    REQUIRE(list.update(d, true) == NeighbourList::Update::rebuilt);
    REQUIRE(list.filtering());
    CHECK(as_set(list.listed_pairs()) == brute_force(d, 0.005));
    CHECK(as_set(list.pairs()) == brute_force(d, 0.0002));
    CHECK(list.pairs().size() < list.listed_pairs().size() / 2);
    // first_pair indexes the active pairs by first disc.
    for (std::size_t k = 0; k < d.size(); ++k)
        for (std::size_t p = list.first_pair(k); p < list.first_pair(k + 1); ++p) CHECK(list.pairs()[p].i == int(k));

    d.x_m[3] += 0.00006;  // less than half the active skin: nothing to do
    CHECK(list.update(d) == NeighbourList::Update::none);
    d.x_m[3] += 0.00006;  // past half the active skin, well within half the skin
    REQUIRE(list.update(d) == NeighbourList::Update::refreshed);
    CHECK(as_set(list.pairs()) == brute_force(d, 0.0002));
    CHECK(as_set(list.listed_pairs()).size() == list.listed_pairs().size());
    // A disc that has moved half the skin since the build, over several refreshes, rebuilds.
    NeighbourList::Update last = NeighbourList::Update::none;
    int refreshes = 0;
    for (int k = 0; k < 10 && last != NeighbourList::Update::rebuilt; ++k) {
        d.x_m[3] += 0.0005;
        last = list.update(d);
        refreshes += last == NeighbourList::Update::refreshed;
    }
    CHECK(last == NeighbourList::Update::rebuilt);
    CHECK(refreshes >= 3);  // 2.5 mm in steps of 0.5 mm
    CHECK(as_set(list.listed_pairs()) == brute_force(d, 0.005));
    CHECK(as_set(list.pairs()) == brute_force(d, 0.0002));
}

TEST_CASE("a pair with an intact bond or a spring stays active however far apart; a broken bond lets it go",
          "[neighbours]") {
    Discs d = testing::scattered_discs(600, 5, 0.5, 0.5);
    NeighbourList list(0.005, 0.0002);
    list.update(d, true);
    REQUIRE(list.filtering());
    // Two listed pairs apart by more than the active skin: one bonded, one with a spring.
    const auto apart = [&](const PairEntry& e) {
        return length(d.position(e.j) - d.position(e.i)) > d.r_m[e.i] + d.r_m[e.j] + 0.0002;
    };
    std::vector<std::pair<int, int>> far;
    for (const PairEntry& e : list.listed_pairs())
        if (apart(e) && far.size() < 2) far.push_back({e.i, e.j});
    REQUIRE(far.size() == 2);
    bonds::BondTable table;
    table.install(far[0].first, far[0].second);
    list.link_bonds(d, table);
    const auto active_index = [&](std::pair<int, int> ij) -> std::ptrdiff_t {
        for (std::size_t p = 0; p < list.pairs().size(); ++p)
            if (list.pairs()[p].i == ij.first && list.pairs()[p].j == ij.second) return std::ptrdiff_t(p);
        return -1;
    };
    const std::ptrdiff_t bonded = active_index(far[0]);
    REQUIRE(bonded >= 0);
    CHECK(list.intact()[std::size_t(bonded)] == 1);
    CHECK(active_index(far[1]) < 0);
    // Give the bonded pair a spring, and force a rebuild: both carry over, and it stays active.
    list.springs_N()[std::size_t(bonded)] = 0.5;
    list.update(d, true, -1.0, &table);
    const std::ptrdiff_t again = active_index(far[0]);
    REQUIRE(again >= 0);
    CHECK(list.springs_N()[std::size_t(again)] == 0.5);
    CHECK(list.pairs()[std::size_t(again)].bond == 0);
    // Broken, but with its spring: still active. Spring gone too: left out.
    table.record_failure(0, bonds::FailureMode::tensile, 0.0);
    list.update(d, true, -1.0, &table);
    REQUIRE(active_index(far[0]) >= 0);
    CHECK(list.intact()[std::size_t(active_index(far[0]))] == 0);
    list.springs_N()[std::size_t(active_index(far[0]))] = 0.0;
    list.update(d, true, -1.0, &table);
    CHECK(active_index(far[0]) < 0);
}

TEST_CASE("in a dense bed every listed pair is active: leaving out so few would not pay", "[neighbours]") {
    Discs d;  // a triangular lattice of touching 8 mm discs: each listed pair touches
    for (int row = 0; row < 30; ++row)
        for (int col = 0; col < 30; ++col) d.add({0.008 * col + 0.004 * (row % 2), 0.008 * 0.8660254 * row}, 0.004, 0.02, 0);
    NeighbourList list(0.0035, 0.0009);
    list.update(d, true);
    CHECK_FALSE(list.filtering());
    CHECK(list.pairs().size() == list.listed_pairs().size());
    CHECK(as_set(list.pairs()) == brute_force(d, 0.0035));
    d.x_m[0] += 0.0006;  // past half the active skin: no refresh without filtering
    CHECK(list.update(d) == NeighbourList::Update::none);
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
    CHECK(list.update(d) == NeighbourList::Update::none);  // nothing moved: no rebuild
    d.x_m[0] += 0.0006;                                     // past half the skin
    CHECK(list.update(d) == NeighbourList::Update::rebuilt);
    REQUIRE(list.pairs().size() > before / 2);
    for (std::size_t k = 0; k < list.pairs().size(); ++k) {
        const PairEntry& p = list.pairs()[k];
        if (p.i == 0) continue;  // disc 0 moved and may have new partners
        CHECK(list.springs_N()[k] == p.i + 0.001 * p.j);
        CHECK(p.bond == p.i);
    }
}
