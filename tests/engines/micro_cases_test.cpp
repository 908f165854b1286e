// The micro cases of section 2.4 on a whole engine: a pair or a handful of
// discs, driven by prescribed velocities, against numbers worked by hand from
// the paper's equations. Every engine is held to them: the plain engine and the
// reference kernel to double precision, the Box2D hybrid to its float
// positions (kFloatTolerance).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "compare/rebound.hpp"
#include "engines/common/close_pairs.hpp"
#include "engines/engine.hpp"
#include "support/paper_soil.hpp"

using namespace soilbin;
using bonds::FailureMode;

namespace {

constexpr double r = 0.0035;  // 7 mm discs
constexpr double dt = 4.0e-5;
// Box2D holds positions in float: at a few millimetres from its origin that is
// ~1e-9 m on overlaps of ~1e-5 m, a relative error of ~1e-4 in spring forces.
constexpr double kFloatTolerance = 1e-3;

double tolerance(const std::string& engine) { return engine != "box2d" ? 1e-9 : kFloatTolerance; }
// Box2D's float positions drift by ~1e-8 m over a few hundred steps of a moving
// disc 7 mm from its origin: k_np times that is 0.01 N.
double force_margin_N(const std::string& engine) { return engine != "box2d" ? 1e-9 : 1e-2; }

using Prepare = std::function<void(World&)>;

// Two 7 mm discs side by side along x at the Box2D origin (the bin's
// mid-depth), with the given overlap, bonded if asked (the special cycle),
// then set in motion by `prepare` before the engine takes the world over.
// Both discs are prescribed: they keep the velocities `prepare` gives them.
std::unique_ptr<Engine> bonded_pair(const std::string& name, const Scenario& s, double overlap_m, bool bond,
                                    const Prepare& prepare) {
    World w;
    const double y = -0.5 * s.bin.depth_m;
    testing::add_small_disc(w, {0.0, y});
    testing::add_small_disc(w, {2 * r - overlap_m, y});
    w.discs.prescribed = {1, 1};
    if (bond) REQUIRE(install_bonds(w, {}) == 1);
    World bonded = std::move(w);
    prepare(bonded);
    return make_engine(name, s, std::move(bonded));
}

// Spins both discs the same way: the contact slips at vt = 2 w r with the
// centres held still, so the overlap stays what it is (pure shear).
Prepare spin_both(double vt_m_per_s) {
    return [vt_m_per_s](World& w) { w.discs.w_rad_per_s = {-0.5 * vt_m_per_s / r, -0.5 * vt_m_per_s / r}; };
}

}  // namespace

TEST_CASE("two bonded discs pulled apart break in tension at the step eq. 1 predicts", "[micro][tension]") {
    const std::string name = GENERATE("plain", "reference", "box2d");
    const bonds::NormalJoints joints = GENERATE(bonds::NormalJoints::fig5, bonds::NormalJoints::linear);
    const bool fig5 = joints == bonds::NormalJoints::fig5;
    const double tol = tolerance(name);
    Scenario s = testing::paper_soil_scenario();
    s.contact.joints = joints;
    const double overlap0 = 1.05e-5, v = 0.01;  // m, m/s (each disc moves at v/2)
    auto engine = bonded_pair(name, s, overlap0, true, [v](World& w) { w.discs.vx_m_per_s = {-0.5 * v, 0.5 * v}; });
    World& w = engine->world();
    // Overlap at the start of step k: overlap0 - k v dt. Eq. 1 fails once it is
    // below -d_c (r_i + r_j) = -3.5e-5 m: k > (1.05e-5 + 3.5e-5) / (0.01 * 4e-5) = 113.75.
    // (overlap0 is chosen so that no step lands exactly on zero overlap.)
    const int expected_step = 114;
    const double eta_n = std::sqrt(2 * 0.023 * 9e5), eta_t = std::sqrt(2 * 0.023 * 6.75e5);
    for (int k = 0; k < expected_step; ++k) {
        engine->step();
        const double overlap = overlap0 - k * v * dt;
        // Force on disc 1 along +x is fn: k delta minus the dashpot on the opening speed v,
        // which under Fig. 5 cannot make the compression branch pull (below 2.26 um of overlap).
        const double compression = 9e5 * overlap - eta_n * v, tension = 6.75e5 * overlap - eta_t * v;  // eqs. 2, 3
        const double fn =
            overlap > 0 ? (fig5 ? std::max(0.0, compression) : compression) : (fig5 ? std::min(0.0, tension) : tension);
        REQUIRE(w.discs.fx_N[1] == Approx(fn).epsilon(tol).margin(force_margin_N(name)));
        REQUIRE(w.bonds.intact_count() == 1);
    }
    engine->step();
    CHECK(w.bonds.broken_count(FailureMode::tensile) == 1);
    CHECK(w.bonds.failure_time_s(0) == Approx(expected_step * dt).epsilon(1e-12));  // the same step on every engine
    CHECK(w.discs.fx_N[1] == 0.0);  // eq. 7: nothing holds them any more
    engine->step();
    CHECK(w.discs.fx_N[1] == 0.0);
}

TEST_CASE("a bonded pair sheared under compression fails at eq. 5, then carries eq. 9", "[micro][shear]") {
    const std::string name = GENERATE("plain", "reference", "box2d");
    const double tol = tolerance(name);
    const Scenario s = testing::paper_soil_scenario();
    const double overlap = 1e-5, vt = 0.01;
    auto engine = bonded_pair(name, s, overlap, true, spin_both(vt));
    World& w = engine->world();
    // e_s after step k is (k + 1) k_sp vt dt = (k + 1) * 0.036 N; the limit is
    // e_n tan(phi) + C = 9 * 1.22984 + 65.9 = 76.9686 N: first exceeded at k = 2138.
    const double en = 9e5 * overlap, limit = en * testing::tan_deg(50.9) + 65.9;
    const int expected_step = static_cast<int>(std::floor(limit / (9e4 * vt * dt)));
    for (int k = 0; k < expected_step; ++k) engine->step();
    REQUIRE(w.bonds.intact_count() == 1);
    // Just before failure: f_s = e_s + eta_s vt (eq. 4); the torque on each disc is r f_s.
    const double eta_s = std::sqrt(2 * 0.023 * 9e4);
    CHECK(w.discs.torque_Nm[0] / r == Approx(expected_step * 9e4 * vt * dt + eta_s * vt).epsilon(tol));
    engine->step();
    CHECK(w.bonds.broken_count(FailureMode::shear_compression) == 1);
    CHECK(w.bonds.failure_time_s(0) == Approx(expected_step * dt).margin(1.5 * dt));
    CHECK(w.discs.torque_Nm[0] / r == Approx(en * testing::tan_deg(50.9)).epsilon(tol));  // eq. 9
    for (int k = 0; k < 100; ++k) engine->step();
    CHECK(w.discs.torque_Nm[0] / r == Approx(en * testing::tan_deg(50.9)).epsilon(tol));  // eq. 10 from now on
    CHECK(w.discs.fx_N[0] == Approx(-en).epsilon(tol));                                   // eq. 2 still pushes
}

TEST_CASE("a bonded pair sheared under tension fails at eq. 6, then carries nothing", "[micro][shear]") {
    const std::string name = GENERATE("plain", "reference", "box2d");
    const Scenario s = testing::paper_soil_scenario();
    const double vt = 0.01;
    // Bonded while touching, then held at a 10 um gap: tension inside the eq. 1 limit.
    auto engine = bonded_pair(name, s, 1e-6, true, [vt](World& w) {
        w.discs.x_m[1] = 2 * r + 1e-5;
        spin_both(vt)(w);
    });
    World& w = engine->world();
    // Tension: the limit is C alone, 65.9 N / 0.036 N per step: first exceeded at k = 1830.
    const int expected_step = static_cast<int>(std::floor(65.9 / (9e4 * vt * dt)));
    for (int k = 0; k < expected_step; ++k) engine->step();
    REQUIRE(w.bonds.intact_count() == 1);
    CHECK(w.discs.fx_N[1] == Approx(6.75e5 * -1e-5).epsilon(tolerance(name) * 10));  // eq. 3: pulled back
    engine->step();
    CHECK(w.bonds.broken_count(FailureMode::shear_tension) == 1);
    CHECK(w.discs.fx_N[1] == 0.0);       // eq. 7
    CHECK(w.discs.torque_Nm[1] == 0.0);  // eq. 8
}

TEST_CASE("an unbonded pair slides at the friction limit of eq. 10", "[micro][friction]") {
    const std::string name = GENERATE("plain", "reference", "box2d");
    const Scenario s = testing::paper_soil_scenario();
    const double overlap = 2e-5, vt = 0.02;
    auto engine = bonded_pair(name, s, overlap, false, spin_both(vt));
    World& w = engine->world();
    for (int k = 0; k < 400; ++k) engine->step();  // 400 * 0.072 N far exceeds the limit
    const double limit = 9e5 * overlap * testing::tan_deg(50.9);
    CHECK(w.discs.torque_Nm[0] / r == Approx(limit).epsilon(tolerance(name)));
    CHECK(w.discs.torque_Nm[1] / r == Approx(limit).epsilon(tolerance(name)));
    CHECK(w.bonds.size() == 0);
}

TEST_CASE("a bond installed on a sheared contact keeps its friction spring, handed to either engine",
          "[micro][friction][handover]") {
    const std::string name = GENERATE("plain", "reference", "box2d");
    const Scenario s = testing::paper_soil_scenario();
    const double overlap = 1e-5, vt = 0.01;  // the spring limit is 9 N tan(50.9 deg) = 11.07 N
    World w;
    testing::add_small_disc(w, {0.0, -0.5 * s.bin.depth_m});
    testing::add_small_disc(w, {2 * r - overlap, -0.5 * s.bin.depth_m});
    w.discs.prescribed = {1, 1};
    spin_both(vt)(w);
    // Sheared on the plain engine (the model as written), then bonded on the spot.
    const std::unique_ptr<Engine> shearing = make_engine("plain", s, std::move(w));
    const int steps = 100;
    for (int k = 0; k < steps; ++k) shearing->step();
    const double es_N = steps * 9e4 * vt * dt;  // eq. 4: 100 * 0.036 N, still sticking
    const std::vector<PairSpring> springs = shearing->pair_springs();
    REQUIRE(springs.size() == 1);
    CHECK(springs[0].es_N == Approx(es_N).epsilon(1e-9));
    World bonded = shearing->take_world();
    REQUIRE(install_bonds(bonded, springs) == 1);
    CHECK(bonded.bonds.shear_spring_N(0) == Approx(es_N).epsilon(1e-9));
    bonded.discs.w_rad_per_s = {0.0, 0.0};  // no more slip: the spring alone acts, no dashpot
    auto engine = make_engine(name, s, std::move(bonded));
    engine->step();
    CHECK(engine->world().bonds.intact_count() == 1);
    CHECK(engine->world().discs.torque_Nm[0] / r == Approx(es_N).epsilon(tolerance(name)));
    CHECK(engine->world().discs.torque_Nm[1] / r == Approx(es_N).epsilon(tolerance(name)));
}

TEST_CASE("a disc dropped on the floor rebounds with a linear spring-dashpot's restitution", "[micro][rebound]") {
    // Against a rigid floor the oscillator has mass m: zeta = eta / (2 sqrt(m k)),
    // e = exp(-pi zeta / sqrt(1 - zeta^2)). With eta = sqrt(2 m_2 k) and m = m_2,
    // zeta = 1/sqrt(2) and e = exp(-pi) = 0.0432. A small dt makes the discrete
    // contact (about 18 steps at Table 2's dt) follow the continuous solution.
    // That is the law without Fig. 5's joint, which lets the dashpot pull while the disc leaves.
    const std::string name = GENERATE("plain", "reference", "box2d");
    Scenario s = testing::paper_soil_scenario();
    s.contact.joints = bonds::NormalJoints::linear;
    s.run.dt_s = 1e-6;
    CHECK(rebound_restitution(s, name) == Approx(std::exp(-std::numbers::pi)).epsilon(0.02));
    // A lighter dashpot: eta = 20 N s/m, zeta = 20 / (2 sqrt(0.023 * 9e5)) = 0.0695.
    s.contact.eta_n_Ns_per_m = 20.0;
    const double zeta = 20.0 / (2.0 * std::sqrt(0.023 * 9e5));
    CHECK(rebound_restitution(s, name) ==
          Approx(std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta))).epsilon(0.01));
}

namespace {
// The restitution of m x'' = -max(0, k x + eta x') (x the overlap, from x = 0
// at x' = v0 > 0): the damped oscillator until its force k x + eta x' first
// reaches zero, the disc's speed then being all it keeps. With
// a = eta / 2m and wd = sqrt(k/m - a^2), x = (v0/wd) e^(-a t) sin(wd t); the
// force's zero is found by bisection on (0, pi/wd], where x is back to 0 and
// the force is -eta v0 e^(-a pi/wd) < 0.
double clamped_restitution(double m_kg, double k_N_per_m, double eta_Ns_per_m) {
    const double a = eta_Ns_per_m / (2.0 * m_kg), wd = std::sqrt(k_N_per_m / m_kg - a * a);
    auto x = [&](double t) { return std::exp(-a * t) * std::sin(wd * t) / wd; };  // per unit v0
    auto xdot = [&](double t) { return std::exp(-a * t) * (std::cos(wd * t) - a / wd * std::sin(wd * t)); };
    auto force = [&](double t) { return k_N_per_m * x(t) + eta_Ns_per_m * xdot(t); };
    double lo = 0.0, hi = std::numbers::pi / wd;
    for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        (force(mid) > 0.0 ? lo : hi) = mid;
    }
    return -xdot(0.5 * (lo + hi));
}
}  // namespace

TEST_CASE("a disc dropped on the floor rebounds with Fig. 5's restitution: the dashpot does not pull",
          "[micro][rebound][joints]") {
    const std::string name = GENERATE("plain", "reference", "box2d");
    Scenario s = testing::paper_soil_scenario();
    REQUIRE(s.contact.joints == bonds::NormalJoints::fig5);
    s.run.dt_s = 1e-6;
    const double m = 0.023, k = 9e5;
    // Table 2's eta = sqrt(2 m_2 k) = 203.5 N s/m, zeta = 1/sqrt(2): the force
    // vanishes at wd t = pi/2, where e = exp(-pi/2) = 0.208 (the linear law's: exp(-pi) = 0.043).
    const double eta = std::sqrt(2 * m * k);
    const double e = clamped_restitution(m, k, eta);
    CHECK(e == Approx(std::exp(-std::numbers::pi / 2)).epsilon(1e-9));
    CHECK(rebound_restitution(s, name) == Approx(e).epsilon(0.005));
    // A lighter dashpot, 20 N s/m: nearer to elastic, and nearer to the linear law.
    s.contact.eta_n_Ns_per_m = 20.0;
    const double e_light = clamped_restitution(m, k, 20.0);
    const double zeta = 20.0 / (2.0 * std::sqrt(m * k));
    CHECK(e_light > std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta)));
    CHECK(rebound_restitution(s, name) == Approx(e_light).epsilon(0.005));
}

TEST_CASE("a resting column of discs carries its own weight at each contact", "[micro][column]") {
    const std::string name = GENERATE("plain", "reference", "box2d");
    Scenario s = testing::paper_soil_scenario();
    s.run.gravity_m_per_s2 = 9.81;
    s.run.global_damping_per_s = 50.0;  // only to reach rest sooner
    s.bin.depth_m = 0.08;               // the column fills it: close to Box2D's origin
    const int n = 10;
    World w;
    for (int k = 0; k < n; ++k) testing::add_small_disc(w, {0.0, -s.bin.depth_m + r + k * 2 * r});
    auto engine = make_engine(name, s, std::move(w));
    for (int k = 0; k < 5000; ++k) engine->step();
    const Discs& d = engine->world().discs;
    // Box2D's float positions resolve ~2e-9 m here, on overlaps of 2.5e-7 to 2.5e-6 m.
    const double tol = name != "box2d" ? 1e-6 : 2e-2;
    const double weight = 0.023 * 9.81;
    // At rest each spring carries the weight above it: k_np delta = (n - k) m g (eq. 2 with no dashpot).
    const double floor_overlap = r - (d.y_m[0] + s.bin.depth_m);
    CHECK(9e5 * floor_overlap == Approx(n * weight).epsilon(tol));
    for (int k = 1; k < n; ++k) {
        const double overlap = 2 * r - (d.y_m[k] - d.y_m[k - 1]);
        CHECK(9e5 * overlap == Approx((n - k) * weight).epsilon(tol));
    }
    for (int k = 0; k < n; ++k) CHECK(d.x_m[k] == 0.0);
}
