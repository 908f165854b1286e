// The guard that stops a run that has blown up (a NaN, or kinetic energy no
// source can have given), naming the step and the disc.
#include <catch2/catch.hpp>

#include <cmath>

#include "scenario/load_scenario.hpp"
#include "simulation/energy_guard.hpp"

using namespace soilbin;

namespace {

World two_discs() {
    World w;
    w.discs.add({0.0, -0.05}, 0.004, 0.0302, 0);
    w.discs.add({0.01, -0.05}, 0.004, 0.0302, 0);
    w.step = 1234;
    return w;
}

Scenario bin_scenario() { return load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/small-bin.toml"); }

}  // namespace

TEST_CASE("the energy guard passes a bed at rest and stops one that gained energy from nowhere", "[simulation]") {
    const Scenario s = bin_scenario();
    World w = two_discs();
    const EnergyGuard guard(s, w);
    CHECK_NOTHROW(guard.check(w, 0.0));
    // Two 30 g discs 7 cm above the small bin's floor hold 2 x 0.0302 x 9.81
    // x 0.07 = 0.0415 J: 100 times that plus 1 J, 5.15 J, bounds the kinetic
    // energy a run can reach.
    CHECK_NOTHROW(guard.check(w, 5.1));
    CHECK_THROWS(guard.check(w, 5.2));
    w.discs.vx_m_per_s[1] = 1000.0;  // 15 kJ
    try {
        guard.check(w, 0.5 * 0.0302 * 1e6);
        FAIL("no stop");
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        CHECK_THAT(what, Catch::Contains("step 1234"));
        CHECK_THAT(what, Catch::Contains("disc 1"));
        CHECK_THAT(what, Catch::Contains("run.dt_s"));
    }
}

TEST_CASE("the energy guard stops a run whose state holds a NaN", "[simulation]") {
    const Scenario s = bin_scenario();
    World w = two_discs();
    const EnergyGuard guard(s, w);
    w.discs.x_m[0] = NAN;
    CHECK_THROWS_WITH(guard.check(w, NAN), Catch::Contains("not a number") && Catch::Contains("disc 0"));
}
