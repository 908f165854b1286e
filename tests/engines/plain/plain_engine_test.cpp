// The plain engine looks for pairs only in neighbouring cells; a pair it
// missed would simply get no force, so its count of touching pairs is held
// to an all-pairs count, in a loose bed whose discs fall together and
// rearrange, and a bond is followed however far it stretches.
#include <catch2/catch.hpp>

#include "engines/plain/plain_engine.hpp"
#include "observers/progress.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/prepare_packing.hpp"

using namespace soilbin;

namespace {

std::size_t touching_pairs_all_pairs(const Discs& d) {
    std::size_t touching = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
        for (std::size_t j = i + 1; j < d.size(); ++j) {
            const double dx = d.x_m[j] - d.x_m[i], dy = d.y_m[j] - d.y_m[i], reach = d.r_m[i] + d.r_m[j];
            touching += dx * dx + dy * dy < reach * reach ? 1 : 0;
        }
    return touching;
}

}  // namespace

TEST_CASE("the plain engine finds every touching pair, step after step", "[plain]") {
    const Scenario s = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/small-bin.toml");
    Progress quiet(false);
    World loose = prepare_packing(s, quiet).world;
    loose.bonds = bonds::BondTable{};
    for (double& r : loose.discs.r_m) r *= 0.8;  // apart, then falling together
    plain::PlainEngine engine(s, loose);
    std::size_t most = 0;
    for (int k = 1; k <= 1500; ++k) {
        // A step counts the pairs touching where it starts.
        const std::size_t expected = k % 50 == 0 ? touching_pairs_all_pairs(engine.world().discs) : 0;
        engine.step();
        if (k % 50 != 0) continue;
        INFO("step " << k);
        CHECK(engine.world().touching_pairs == expected);
        most = std::max(most, expected);
    }
    REQUIRE(most > 100);
}

TEST_CASE("the plain engine keeps a bond acting beyond its cells until it breaks", "[plain]") {
    const Scenario s = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/teaching/01-bond-in-tension.toml");
    Progress quiet(false);
    World w = prepare_packing(s, quiet).world;
    REQUIRE(w.bonds.size() == 1);
    // Pulled 3 diameters apart in one go: no cell holds both, the bond is intact.
    const std::int32_t j = w.bonds.second(0);
    w.discs.x_m[static_cast<std::size_t>(j)] += 6.0 * w.discs.r_m[static_cast<std::size_t>(j)];
    plain::PlainEngine engine(s, w);
    engine.step();
    CHECK(!engine.world().bonds.intact(0));  // eq. 1: far past -d_c (r_i + r_j)
    CHECK(engine.world().bonds.mode(0) == bonds::FailureMode::tensile);
}
