// The law of section 2.4 on one pair, numbers worked by hand from Table 2.
#include <catch2/catch.hpp>

#include "bonds/contact_law.hpp"
#include "scenario/derived.hpp"
#include "support/paper_soil.hpp"

using namespace soilbin;
using namespace soilbin::bonds;

namespace {
const LawParams law = soil_law(testing::paper_soil_scenario());
const double dt = 4.0e-5;
constexpr double sum_r = 0.007;  // two 7 mm discs
}  // namespace

TEST_CASE("compression follows eq. 2: k_np delta plus the normal dashpot", "[bonds]") {
    double es = 0.0;
    bool intact = true;
    // delta = 1e-5 m, closing at 0.01 m/s: 9e5 * 1e-5 + 203.47 * 0.01 = 9.0 + 2.0347 N.
    const PairForce f = pair_force(law, {1e-5, sum_r, -0.01, 0.0}, dt, es, intact);
    CHECK(f.fn_N == Approx(9.0 + std::sqrt(2 * 0.023 * 9e5) * 0.01).epsilon(1e-12));
    CHECK(intact);
}

TEST_CASE("a bond in tension follows eq. 3 and breaks past -d_c (r_i + r_j) (eq. 1)", "[bonds]") {
    double es = 0.0;
    bool intact = true;
    // Limit: -0.005 * 0.007 = -3.5e-5 m. Just inside: k_t delta = 6.75e5 * -3.4e-5 = -22.95 N.
    PairForce f = pair_force(law, {-3.4e-5, sum_r, 0.0, 0.0}, dt, es, intact);
    CHECK(intact);
    CHECK(f.fn_N == Approx(-22.95).epsilon(1e-12));
    f = pair_force(law, {-3.6e-5, sum_r, 0.0, 0.0}, dt, es, intact);
    CHECK_FALSE(intact);
    CHECK(f.failed == FailureMode::tensile);
    CHECK(f.fn_N == 0.0);  // eq. 7
    CHECK(f.fs_N == 0.0);  // eq. 8
}

TEST_CASE("an unbonded pair carries no tension", "[bonds]") {
    double es = 5.0;
    bool intact = false;
    const PairForce f = pair_force(law, {-1e-6, sum_r, 0.0, 0.0}, dt, es, intact);
    CHECK(f.fn_N == 0.0);
    CHECK(f.fs_N == 0.0);
    CHECK(es == 0.0);  // history ends when the pair separates
}

TEST_CASE("shear under compression fails at eq. 5 and then carries eq. 9", "[bonds]") {
    // delta = 1e-5 m: e_n = 9 N; limit 9 tan(50.9 deg) + 65.9 = 11.0686 + 65.9 N.
    const double en = 9.0, limit = en * testing::tan_deg(50.9) + 65.9;
    bool intact = true;
    double es = limit - 0.01;
    PairForce f = pair_force(law, {1e-5, sum_r, 0.0, 0.0}, dt, es, intact);
    CHECK(intact);
    CHECK(f.fs_N == Approx(limit - 0.01));
    // A slip of 0.02 N / k_sp in one step takes the spring past the limit.
    const double vt = 0.02 / (9e4 * dt);
    f = pair_force(law, {1e-5, sum_r, 0.0, vt}, dt, es, intact);
    CHECK_FALSE(intact);
    CHECK(f.failed == FailureMode::shear_compression);
    CHECK(f.fs_N == Approx(en * testing::tan_deg(50.9)).epsilon(1e-12));  // eq. 9
    CHECK(f.fn_N == Approx(en));                                           // eq. 2 goes on
}

TEST_CASE("shear under tension fails at eq. 6 and then carries nothing (eqs. 7, 8)", "[bonds]") {
    bool intact = true;
    double es = 65.9 - 0.01;
    PairForce f = pair_force(law, {-1e-5, sum_r, 0.0, 0.0}, dt, es, intact);
    CHECK(intact);
    CHECK(f.fn_N == Approx(6.75e5 * -1e-5));
    f = pair_force(law, {-1e-5, sum_r, 0.0, -0.02 / (9e4 * dt)}, dt, es, intact);
    CHECK(intact);  // |e_s| shrinks: no failure
    es = 65.9 - 0.01;
    f = pair_force(law, {-1e-5, sum_r, 0.0, 0.02 / (9e4 * dt)}, dt, es, intact);
    CHECK_FALSE(intact);
    CHECK(f.failed == FailureMode::shear_tension);
    CHECK(f.fn_N == 0.0);
    CHECK(f.fs_N == 0.0);
}

TEST_CASE("a broken or unbonded contact slides at Coulomb's limit, eq. 10", "[bonds]") {
    bool intact = false;
    double es = 0.0;
    const double limit = 9.0 * testing::tan_deg(50.9);
    PairForce f{};
    for (int k = 0; k < 200; ++k) f = pair_force(law, {1e-5, sum_r, 0.0, 0.05}, dt, es, intact);
    // 200 steps of 9e4 * 0.05 * 4e-5 = 0.18 N would reach 36 N; the cap holds it at 11.07 N.
    CHECK(es == Approx(limit).epsilon(1e-12));
    CHECK(f.fs_N == Approx(limit).epsilon(1e-12));
    CHECK(f.cs_Ns_per_m == 0.0);  // no dashpot while sliding
    CHECK_FALSE(intact);
}

TEST_CASE("the tangential spring is incremental: e_s += k_sp vt dt (eq. 4)", "[bonds]") {
    bool intact = true;
    double es = 0.0;
    const double eta_s = std::sqrt(2 * 0.023 * 9e4);
    const PairForce f = pair_force(law, {1e-5, sum_r, 0.0, 0.01}, dt, es, intact);
    CHECK(es == Approx(9e4 * 0.01 * dt).epsilon(1e-12));
    CHECK(f.fs_N == Approx(9e4 * 0.01 * dt + eta_s * 0.01).epsilon(1e-12));
    CHECK(f.cs_Ns_per_m == Approx(eta_s));
}
