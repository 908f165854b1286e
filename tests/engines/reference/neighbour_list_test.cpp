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

TEST_CASE("a pair with an intact bond or a spring stays active however far apart, a broken bond lets it go",
          "[neighbours]") {
    Discs d = testing::scattered_discs(600, 5, 0.5, 0.5);
    NeighbourList list(0.005, 0.0002);
    list.update(d, true);
    REQUIRE(list.filtering());
    const auto apart = [&](const PairEntry& e) {
        return length(d.position(e.j) - d.position(e.i)) > d.r_m[e.i] + d.r_m[e.j] + 0.0002;
    };
    const auto active_index = [&](std::pair<int, int> ij) -> std::ptrdiff_t {
        for (std::size_t p = 0; p < list.pairs().size(); ++p)
            if (list.pairs()[p].i == ij.first && list.pairs()[p].j == ij.second) return std::ptrdiff_t(p);
        return -1;
    };
    // A listed pair apart by more than the active skin, and an active one that touches nearly.
    std::pair<int, int> far{-1, -1}, near{-1, -1};
    for (const PairEntry& e : list.listed_pairs())
        if (apart(e) && far.first < 0) far = {e.i, e.j};
    REQUIRE(far.first >= 0);
    REQUIRE(!list.pairs().empty());
    near = {list.pairs()[0].i, list.pairs()[0].j};
    REQUIRE(active_index(far) < 0);
    bonds::BondTable table;
    table.install(far.first, far.second);
    list.link_bonds(d, table);
    REQUIRE(active_index(far) >= 0);
    CHECK(list.intact()[std::size_t(active_index(far))] == 1);
    // Moving another disc past half the active skin refreshes without a rebuild.
    const int mover = far.first == 7 || far.second == 7 || near.first == 7 || near.second == 7 ? 8 : 7;
    const auto refresh = [&] {
        d.x_m[std::size_t(mover)] += 0.00015;
        return list.update(d, false, -1.0, &table);
    };
    // The bond breaks with its spring stretched: still active across refreshes and a rebuild.
    list.springs_N()[std::size_t(active_index(far))] = 0.5;
    table.record_failure(0, bonds::FailureMode::tensile, 0.0);
    REQUIRE(refresh() == NeighbourList::Update::refreshed);
    REQUIRE(active_index(far) >= 0);
    CHECK(list.intact()[std::size_t(active_index(far))] == 0);
    CHECK(list.springs_N()[std::size_t(active_index(far))] == 0.5);
    list.update(d, true, -1.0, &table);
    REQUIRE(active_index(far) >= 0);
    CHECK(list.springs_N()[std::size_t(active_index(far))] == 0.5);
    CHECK(list.pairs()[std::size_t(active_index(far))].bond == 0);
    // Its spring gone (as the law clears it once the pair is apart): left out at the next refresh.
    list.springs_N()[std::size_t(active_index(far))] = 0.0;
    REQUIRE(refresh() == NeighbourList::Update::refreshed);
    CHECK(active_index(far) < 0);
    // A bond installed on an active pair survives refreshes and rebuilds.
    const std::int32_t b = table.install(near.first, near.second);
    list.pairs()[std::size_t(active_index(near))].bond = b;
    list.intact()[std::size_t(active_index(near))] = 1;
    REQUIRE(refresh() == NeighbourList::Update::refreshed);
    REQUIRE(active_index(near) >= 0);
    CHECK(list.pairs()[std::size_t(active_index(near))].bond == b);
    CHECK(list.intact()[std::size_t(active_index(near))] == 1);
    list.update(d, true, -1.0, &table);
    REQUIRE(active_index(near) >= 0);
    CHECK(list.pairs()[std::size_t(active_index(near))].bond == b);
    CHECK(list.intact()[std::size_t(active_index(near))] == 1);
}

TEST_CASE("in a dense bed every listed pair is active: leaving out so few would not pay", "[neighbours]") {
    Discs d;  // a triangular lattice of touching 8 mm discs: each listed pair touches
    for (int row = 0; row < 30; ++row)
        for (int col = 0; col < 30; ++col)
            d.add({0.008 * col + 0.004 * (row % 2), 0.008 * 0.8660254 * row}, 0.004, 0.02, 0);
    NeighbourList list(0.0035, 0.0009);
    list.update(d, true);
    CHECK_FALSE(list.filtering());
    CHECK(list.pairs().size() == list.listed_pairs().size());
    CHECK(as_set(list.pairs()) == brute_force(d, 0.0035));
    d.x_m[0] += 0.0006;  // past half the active skin: no refresh without filtering
    CHECK(list.update(d) == NeighbourList::Update::none);
}

TEST_CASE("pairs keep their history across a rebuild, new pairs start clean", "[neighbours]") {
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
    d.x_m[0] += 0.0006;                                    // past half the skin
    CHECK(list.update(d) == NeighbourList::Update::rebuilt);
    REQUIRE(list.pairs().size() > before / 2);
    for (std::size_t k = 0; k < list.pairs().size(); ++k) {
        const PairEntry& p = list.pairs()[k];
        if (p.i == 0) continue;  // disc 0 moved and may have new partners
        CHECK(list.springs_N()[k] == p.i + 0.001 * p.j);
        CHECK(p.bond == p.i);
    }
}
