// A contact through the shared loads (engines/common/disc_loads.hpp): what
// Fig. 5's joints leave of its dashpot in the per-disc implicit matrix.
#include <catch2/catch.hpp>

#include <cmath>

#include "engines/common/disc_loads.hpp"
#include "scenario/derived.hpp"
#include "support/paper_soil.hpp"

using namespace soilbin;

namespace {
constexpr double r = 0.0035;  // 7 mm discs
constexpr double dt = 4.0e-5;
const double eta_n = std::sqrt(2 * 0.023 * 9e5);

bonds::LawParams law_with(bonds::NormalJoints joints) {
    Scenario s = testing::paper_soil_scenario();
    s.contact.joints = joints;
    return soil_law(s);
}

// Two unbonded 7 mm discs along x overlapping by 3 um and opening at 0.1 m/s:
// eq. 2 gives 2.7 - 20.347 = -17.647 N. Disc 0's load with the implicit scheme.
LoadSum opening_pair_load(bonds::NormalJoints joints, ContactOutcome& c) {
    World w;
    testing::add_small_disc(w, {0.0, 0.0});
    testing::add_small_disc(w, {2 * r - 3e-6, 0.0});
    w.discs.vx_m_per_s = {-0.05, 0.05};
    bool intact = false;
    double es = 0.0;
    REQUIRE(evaluate_disc_pair(law_with(joints), w.discs, 0, 1, intact, es, dt, c));
    LoadSum si, sj;
    add_pair_load(si, sj, true, c, r, r);
    return si;
}

// A 7 mm disc 3 um into the floor (n = -y, towards the floor), leaving it at 0.1 m/s.
LoadSum leaving_floor_load(bonds::NormalJoints joints, ContactOutcome& c) {
    const SurfaceContact floor{r - 3e-6, {0.0, -1.0}};
    double es = 0.0;
    const bonds::LawParams wall = law_with(joints);
    c = evaluate_rigid_contact(wall, {0.0, 0.1}, 0.0, r, floor, Vec2{}, es, dt);
    LoadSum s;
    add_rigid_outcome(s, true, c, r);
    return s;
}
}  // namespace

TEST_CASE("a disc pair held at Fig. 5's joint adds no normal dashpot to the implicit matrix",
          "[engines][joints][damping]") {
    ContactOutcome c;
    const LoadSum held = opening_pair_load(bonds::NormalJoints::fig5, c);
    CHECK(c.force.fn_N == 0.0);
    CHECK(c.force.cn_Ns_per_m == 0.0);
    CHECK(held.fx_N == 0.0);
    CHECK(held.damping.xx == 0.0);  // n = x: the normal dashpot's only entry
    CHECK(held.damping.xy == 0.0);
    CHECK(held.damping.yy > 0.0);  // the tangential dashpot (along t = y) still acts
    // The linear law pulls disc 0 towards disc 1 and treats the whole dashpot implicitly.
    const LoadSum pulled = opening_pair_load(bonds::NormalJoints::linear, c);
    CHECK(c.force.fn_N == Approx(2.7 - 0.1 * eta_n).epsilon(1e-6));
    CHECK(pulled.fx_N == Approx(-(2.7 - 0.1 * eta_n)).epsilon(1e-6));
    CHECK(pulled.damping.xx == eta_n);
}

TEST_CASE("a disc leaving the floor is not pulled back, and its held contact adds no dashpot",
          "[engines][joints][damping]") {
    ContactOutcome c;
    const LoadSum held = leaving_floor_load(bonds::NormalJoints::fig5, c);
    CHECK(c.touching);
    CHECK(c.force.fn_N == 0.0);
    CHECK(held.fy_N == 0.0);
    CHECK(held.damping.yy == 0.0);  // n = -y
    const LoadSum pulled = leaving_floor_load(bonds::NormalJoints::linear, c);
    CHECK(pulled.fy_N == Approx(2.7 - 0.1 * eta_n).epsilon(1e-6));  // -fn n: towards the floor
    CHECK(pulled.damping.yy == eta_n);
}
