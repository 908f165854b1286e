// The rebound of `compare --seeds`: a disc dropped on the floor comes back
// with the restitution the contact law's normal joints give (worked by hand),
// the same on every engine.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "compare/rebound.hpp"
#include "support/paper_soil.hpp"

using namespace soilbin;

TEST_CASE("a dropped disc rebounds with its joints' restitution, the same on every engine", "[compare][rebound]") {
    Scenario s = testing::paper_soil_scenario();  // Table 2: the smallest disc 7 mm, 0.023 kg
    // At Table 2's step the engines agree to float rounding (Box2D holds floats).
    const double reference = rebound_restitution(s, "reference");
    CHECK(rebound_restitution(s, "plain") == reference);
    CHECK(rebound_restitution(s, "box2d") == Approx(reference).epsilon(1e-4));
    // With a small step, the continuous law (micro_cases_test.cpp): the 7 mm
    // disc, eta = sqrt(2 m_2 k), zeta = 1/sqrt(2): Fig. 5's joints let go
    // where the force would pull, at wd t = pi/2, e = exp(-pi/2); the linear
    // dashpot pulls to the end of the oscillation, e = exp(-pi).
    s.run.dt_s = 1e-6;
    CHECK(rebound_restitution(s, "reference") == Approx(std::exp(-std::numbers::pi / 2)).epsilon(0.005));
    s.contact.joints = bonds::NormalJoints::linear;
    CHECK(rebound_restitution(s, "reference") == Approx(std::exp(-std::numbers::pi)).epsilon(0.02));
}
