// The micro cases of section 2.4 on a whole engine: a pair or a handful of
// discs, driven by prescribed velocities, against numbers worked by hand from
// the paper's equations. Written against the Engine interface so that every
// engine can be held to them.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "engines/engine.hpp"
#include "engines/reference/reference_engine.hpp"
#include "support/paper_soil.hpp"

using namespace soilbin;
using bonds::FailureMode;

namespace {

constexpr double r = 0.0035;  // 7 mm discs
constexpr double dt = 4.0e-5;

// Two 7 mm discs side by side along x with the given overlap, bonded if they
// overlap at installation. The returned engine's discs are prescribed.
std::unique_ptr<reference::ReferenceEngine> bonded_pair(const Scenario& s, double overlap_m, bool bond) {
    World w;
    testing::add_small_disc(w, {0.0, 0.0});
    testing::add_small_disc(w, {2 * r - overlap_m, 0.0});
    w.discs.prescribed = {1, 1};
    auto engine = std::make_unique<reference::ReferenceEngine>(s, std::move(w));
    if (bond) REQUIRE(engine->install_bonds() == 1);
    return engine;
}

// Spins both discs the same way: the contact slips at vt = 2 w r with the
// centres held still, so the overlap stays what it is (pure shear).
void spin_both(World& w, double vt_m_per_s) {
    w.discs.w_rad_per_s = {-0.5 * vt_m_per_s / r, -0.5 * vt_m_per_s / r};
}

}  // namespace

TEST_CASE("two bonded discs pulled apart break in tension at the step eq. 1 predicts", "[micro][tension]") {
    const Scenario s = testing::paper_soil_scenario();
    const double overlap0 = 1.05e-5, v = 0.01;  // m, m/s (each disc moves at v/2)
    auto engine = bonded_pair(s, overlap0, true);
    World& w = engine->world();
    w.discs.vx_m_per_s = {-0.5 * v, 0.5 * v};
    // Overlap at the start of step k: overlap0 - k v dt. Eq. 1 fails once it is
    // below -d_c (r_i + r_j) = -3.5e-5 m: k > (1.05e-5 + 3.5e-5) / (0.01 * 4e-5) = 113.75.
    // (overlap0 is chosen so that no step lands exactly on zero overlap.)
    const int expected_step = 114;
    const double eta_n = std::sqrt(2 * 0.023 * 9e5), eta_t = std::sqrt(2 * 0.023 * 6.75e5);
    for (int k = 0; k < expected_step; ++k) {
        engine->step();
        const double overlap = overlap0 - k * v * dt;
        // Force on disc 1 along +x is fn: k delta minus the dashpot on the opening speed v.
        const double fn = overlap > 0 ? 9e5 * overlap - eta_n * v : 6.75e5 * overlap - eta_t * v;  // eqs. 2, 3
        REQUIRE(w.discs.fx_N[1] == Approx(fn).epsilon(1e-9).margin(1e-9));
        REQUIRE(w.bonds.intact_count() == 1);
    }
    engine->step();
    CHECK(w.bonds.broken_count(FailureMode::tensile) == 1);
    CHECK(w.bonds.failure_time_s(0) == Approx(expected_step * dt).epsilon(1e-12));
    CHECK(w.discs.fx_N[1] == 0.0);  // eq. 7: nothing holds them any more
    engine->step();
    CHECK(w.discs.fx_N[1] == 0.0);
}

TEST_CASE("a bonded pair sheared under compression fails at eq. 5, then carries eq. 9", "[micro][shear]") {
    const Scenario s = testing::paper_soil_scenario();
    const double overlap = 1e-5, vt = 0.01;
    auto engine = bonded_pair(s, overlap, true);
    World& w = engine->world();
    spin_both(w, vt);
    // e_s after step k is (k + 1) k_sp vt dt = (k + 1) * 0.036 N; the limit is
    // e_n tan(phi) + C = 9 * 1.22984 + 65.9 = 76.9686 N: first exceeded at k = 2138.
    const double en = 9e5 * overlap, limit = en * testing::tan_deg(50.9) + 65.9;
    const int expected_step = static_cast<int>(std::floor(limit / (9e4 * vt * dt)));
    for (int k = 0; k < expected_step; ++k) engine->step();
    REQUIRE(w.bonds.intact_count() == 1);
    // Just before failure: f_s = e_s + eta_s vt (eq. 4); the torque on each disc is r f_s.
    const double eta_s = std::sqrt(2 * 0.023 * 9e4);
    CHECK(w.discs.torque_Nm[0] / r == Approx(expected_step * 9e4 * vt * dt + eta_s * vt).epsilon(1e-9));
    engine->step();
    CHECK(w.bonds.broken_count(FailureMode::shear_compression) == 1);
    CHECK(w.bonds.failure_time_s(0) == Approx(expected_step * dt));
    CHECK(w.discs.torque_Nm[0] / r == Approx(en * testing::tan_deg(50.9)).epsilon(1e-9));  // eq. 9
    for (int k = 0; k < 100; ++k) engine->step();
    CHECK(w.discs.torque_Nm[0] / r == Approx(en * testing::tan_deg(50.9)).epsilon(1e-9));  // eq. 10 from now on
    CHECK(w.discs.fx_N[0] == Approx(-en).epsilon(1e-9));                                    // eq. 2 still pushes
}

TEST_CASE("a bonded pair sheared under tension fails at eq. 6, then carries nothing", "[micro][shear]") {
    const Scenario s = testing::paper_soil_scenario();
    const double vt = 0.01;
    auto engine = bonded_pair(s, 1e-6, true);
    World& w = engine->world();
    w.discs.x_m[1] = 2 * r + 1e-5;  // pulled to a 10 um gap: tension inside the eq. 1 limit
    spin_both(w, vt);
    // Tension: the limit is C alone, 65.9 N / 0.036 N per step: first exceeded at k = 1830.
    const int expected_step = static_cast<int>(std::floor(65.9 / (9e4 * vt * dt)));
    for (int k = 0; k < expected_step; ++k) engine->step();
    REQUIRE(w.bonds.intact_count() == 1);
    CHECK(w.discs.fx_N[1] == Approx(6.75e5 * -1e-5).epsilon(1e-9));  // eq. 3: pulled back
    engine->step();
    CHECK(w.bonds.broken_count(FailureMode::shear_tension) == 1);
    CHECK(w.discs.fx_N[1] == 0.0);        // eq. 7
    CHECK(w.discs.torque_Nm[1] == 0.0);   // eq. 8
}

TEST_CASE("an unbonded pair slides at the friction limit of eq. 10", "[micro][friction]") {
    const Scenario s = testing::paper_soil_scenario();
    const double overlap = 2e-5, vt = 0.02;
    auto engine = bonded_pair(s, overlap, false);
    World& w = engine->world();
    spin_both(w, vt);
    for (int k = 0; k < 400; ++k) engine->step();  // 400 * 0.072 N far exceeds the limit
    const double limit = 9e5 * overlap * testing::tan_deg(50.9);
    CHECK(w.discs.torque_Nm[0] / r == Approx(limit).epsilon(1e-9));
    CHECK(w.discs.torque_Nm[1] / r == Approx(limit).epsilon(1e-9));
    CHECK(w.bonds.size() == 0);
}

namespace {
// Drops a 7 mm disc onto the floor at v0 without gravity and returns its
// speed once it has left the floor again.
double rebound_speed(Scenario s, double v0) {
    World w;
    testing::add_small_disc(w, {0.0, -s.bin.depth_m + r + 1e-5});
    w.discs.vy_m_per_s = {-v0};
    reference::ReferenceEngine engine(s, std::move(w));
    const auto steps = static_cast<int>(std::ceil(2e-2 / s.run.dt_s));
    for (int k = 0; k < steps; ++k) engine.step();
    REQUIRE(engine.world().discs.y_m[0] > -s.bin.depth_m + r);  // airborne again
    return engine.world().discs.vy_m_per_s[0];
}
}  // namespace

TEST_CASE("a disc dropped on the floor rebounds with a linear spring-dashpot's restitution", "[micro][rebound]") {
    // Against a rigid floor the oscillator has mass m: zeta = eta / (2 sqrt(m k)),
    // e = exp(-pi zeta / sqrt(1 - zeta^2)). With eta = sqrt(2 m_2 k) and m = m_2,
    // zeta = 1/sqrt(2) and e = exp(-pi) = 0.0432. A small dt makes the discrete
    // contact (about 18 steps at Table 2's dt) follow the continuous solution.
    Scenario s = testing::paper_soil_scenario();
    s.run.dt_s = 1e-6;
    const double v0 = 0.5;
    CHECK(rebound_speed(s, v0) / v0 == Approx(std::exp(-std::numbers::pi)).epsilon(0.02));
    // A lighter dashpot: eta = 20 N s/m, zeta = 20 / (2 sqrt(0.023 * 9e5)) = 0.0695.
    s.contact.eta_n_Ns_per_m = 20.0;
    const double zeta = 20.0 / (2.0 * std::sqrt(0.023 * 9e5));
    CHECK(rebound_speed(s, v0) / v0 == Approx(std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta))).epsilon(0.01));
}

TEST_CASE("a resting column of discs carries its own weight at each contact", "[micro][column]") {
    Scenario s = testing::paper_soil_scenario();
    s.run.gravity_m_per_s2 = 9.81;
    const int n = 10;
    World w;
    for (int k = 0; k < n; ++k) testing::add_small_disc(w, {0.0, -s.bin.depth_m + r + k * 2 * r});
    reference::ReferenceEngine engine(s, std::move(w));
    engine.set_global_damping_per_s(50.0);  // only to reach rest sooner
    for (int k = 0; k < 5000; ++k) engine.step();
    const Discs& d = engine.world().discs;
    const double weight = 0.023 * 9.81;
    // At rest each spring carries the weight above it: k_np delta = (n - k) m g (eq. 2 with no dashpot).
    const double floor_overlap = r - (d.y_m[0] + s.bin.depth_m);
    CHECK(9e5 * floor_overlap == Approx(n * weight).epsilon(1e-6));
    for (int k = 1; k < n; ++k) {
        const double overlap = 2 * r - (d.y_m[k] - d.y_m[k - 1]);
        CHECK(9e5 * overlap == Approx((n - k) * weight).epsilon(1e-6));
    }
    for (int k = 0; k < n; ++k) CHECK(d.x_m[k] == 0.0);
}
