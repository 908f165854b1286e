// Teaching demos 1 and 2 (docs/tutorials/01-, 02-): one bonded pair from its
// scenario file, stepped by hand, against numbers worked from Table 2 and the
// paper's equations, as the tutorials work them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "support/paper_soil.hpp"
#include "support/run_command.hpp"
#include "teaching/teaching_runs.hpp"

using namespace soilbin;
using bonds::FailureMode;

namespace {

constexpr double dt = 4.0e-5;                                                            // Table 2
const double eta_t = std::sqrt(2 * 0.023 * 6.75e5), eta_s = std::sqrt(2 * 0.023 * 9e4);  // section 2.5

// What the pair felt on the last step its bond was intact, and the step after.
struct Break {
    double time_s = -1;
    Discs before, after;
};

Break step_until_broken(Engine& engine, int max_steps) {
    Break b;
    World& w = engine.world();
    for (int k = 0; k < max_steps && w.bonds.broken_total() == 0; ++k) {
        b.before = w.discs;
        engine.step();
    }
    REQUIRE(w.bonds.broken_total() == 1);
    b.time_s = w.bonds.failure_time_s(0);
    b.after = w.discs;
    return b;
}

}  // namespace

TEST_CASE("demo 1: the bond breaks in tension once the pair has opened d_c (r_i + r_j) (eq. 1)", "[teaching]") {
    const Scenario s = testing::teaching_scenario("01-bond-in-tension.toml");
    auto engine = testing::prepared_engine(s);
    REQUIRE(engine->world().bonds.size() == 1);                         // bonded at 1 um of overlap
    const double r_i = 0.004, r_j = 0.0035, overlap0 = 1e-6, v = 1e-3;  // the CSV
    // Eq. 1 fails once the overlap is below -d_c (r_i + r_j) = -37.5 um: after
    // (1 + 37.5) um / 1 mm/s = 0.0385 s, on step 963 (the overlap at the start
    // of step k is overlap0 - k v dt; 962.5 steps land between two).
    const double opening_limit_m = s.contact.dc * (r_i + r_j);
    REQUIRE(opening_limit_m == Approx(37.5e-6).epsilon(1e-12));
    const Break b = step_until_broken(*engine, 2000);
    CHECK(engine->world().bonds.mode(0) == FailureMode::tensile);
    CHECK(b.time_s == Approx((overlap0 + opening_limit_m) / v).margin(1.5 * dt));
    // On its last step the bond pulled with eq. 3 at almost the whole opening:
    // k_t (overlap0 - 962 v dt) - eta_t v = -25.30 - 0.18 N (the tutorial's 25.3 N).
    const double last_overlap = overlap0 - std::floor((overlap0 + opening_limit_m) / (v * dt)) * v * dt;
    CHECK(b.before.fx_N[1] == Approx(6.75e5 * last_overlap - eta_t * v).epsilon(1e-9));
    CHECK(6.75e5 * opening_limit_m == Approx(25.3).epsilon(1e-3));
    CHECK(b.after.fx_N[1] == 0.0);  // eq. 7
}

TEST_CASE("demo 1: summary.json reports the one tensile break at the time the tutorial reads", "[teaching]") {
    // As the tutorial runs it, pictures and plots included.
    const auto results = std::filesystem::temp_directory_path() / "soilbin-teaching-01-cli";
    std::filesystem::remove_all(results);
    const auto run =
        testing::run_soilbin("run scenarios/teaching/01-bond-in-tension.toml --quiet --out " + results.string());
    REQUIRE(run.exit_code == 0);
    const auto summary = testing::read_summary(results);
    CHECK(summary["bonds_broken"]["tensile"] == 1);
    CHECK(summary["bonds_broken"]["shear_compression"] == 0);
    CHECK(summary["bonds_broken"]["shear_tension"] == 0);
    CHECK(summary["first_failure_time_s"].get<double>() == Approx(0.0385).margin(1.5 * dt));
    // timeseries.csv, every 10 steps: the load on the moving disc follows eq. 3
    // down to the sample after step 960, k_t (1 um - 959 x 0.04 um) - eta_t v
    // = -25.39 N (k_np would give -33.8 N), and is 0 once the bond has broken.
    const auto [time, fx] = testing::timeseries_columns(results, "time_s", "disc1_fx_N");
    CHECK(*std::min_element(fx.begin(), fx.end()) == Approx(6.75e5 * (1e-6 - 959 * 4e-8) - eta_t * 1e-3).margin(0.1));
    CHECK(fx.back() == 0.0);
    // ... and the plot of it that the tutorial shows.
    CHECK(std::filesystem::file_size(results / "plots" / "prescribed_discs.png") > 1000);
}

TEST_CASE("demo 2a: sheared under compression, the bond fails at eq. 5's limit and keeps eq. 9's friction",
          "[teaching]") {
    const Scenario s = testing::teaching_scenario("02-bond-in-shear-compression.toml");
    auto engine = testing::prepared_engine(s);
    const double r = 0.0035, vt = 0.01, en = 9e5 * 2e-5;  // 20 um of overlap: e_n = 18 N (eq. 2)
    // Eq. 5: e_n tan(phi) + C = 18 x 1.2305 + 65.9 = 88.05 N, reached by
    // e_s = k_sp v_t t (eq. 4) at t = 88.05 / 900 = 0.0978 s.
    const double limit = en * testing::tan_deg(50.9) + 65.9;
    const Break b = step_until_broken(*engine, 4000);
    CHECK(engine->world().bonds.mode(0) == FailureMode::shear_compression);
    CHECK(b.time_s == Approx(limit / (9e4 * vt)).margin(1.5 * dt));
    // Just before: f_s = e_s + eta_s v_t (eq. 4) with e_s within one step's
    // growth (0.036 N) of the limit; the torque on each disc is r f_s.
    CHECK(b.before.torque_Nm[0] / r == Approx(limit + eta_s * vt).margin(9e4 * vt * dt));
    // After: the cohesion is gone, friction stays (eq. 9) and eq. 2 still pushes.
    CHECK(b.after.torque_Nm[0] / r == Approx(en * testing::tan_deg(50.9)).epsilon(1e-9));
    CHECK(b.after.fx_N[0] == Approx(-en).epsilon(1e-9));
}

TEST_CASE("demo 2b: sheared under tension, the bond fails at C alone (eq. 6) and nothing is left", "[teaching]") {
    const Scenario s = testing::teaching_scenario("02-bond-in-shear-tension.toml");
    auto engine = testing::prepared_engine(s);
    const double r = 0.0035, vt = 0.01, vx = 2e-4, overlap0 = 1e-6;
    // Eq. 6: |e_s| > C = 65.9 N at t = 65.9 / 900 = 0.0732 s, by when the
    // pair has opened 0.2 mm/s x 0.0732 s - 1 um = 13.6 um < 35 um (eq. 1 holds).
    const Break b = step_until_broken(*engine, 4000);
    CHECK(engine->world().bonds.mode(0) == FailureMode::shear_tension);
    CHECK(b.time_s == Approx(65.9 / (9e4 * vt)).margin(1.5 * dt));
    CHECK(b.before.torque_Nm[0] / r == Approx(65.9 + eta_s * vt).margin(9e4 * vt * dt));
    // ... pulled back by eq. 3 at the opening of that step (one step: 0.005 N).
    const double overlap = overlap0 - vx * b.time_s;
    CHECK(b.before.fx_N[1] == Approx(6.75e5 * overlap - eta_t * vx).margin(0.01));
    CHECK(b.after.fx_N[1] == 0.0);       // eq. 7
    CHECK(b.after.torque_Nm[1] == 0.0);  // eq. 8
}
