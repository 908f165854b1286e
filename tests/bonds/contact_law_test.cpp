// The law of section 2.4 on one pair, numbers worked by hand from Table 2.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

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
    CHECK(f.fn_N == Approx(en));                                          // eq. 2 goes on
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

namespace {
LawParams law_with(NormalJoints joints) {
    LawParams p = law;
    p.joints = joints;
    return p;
}
const double eta_n = std::sqrt(2 * 0.023 * 9e5);     // 203.47 N s/m
const double eta_t = std::sqrt(2 * 0.023 * 6.75e5);  // 176.21 N s/m
}  // namespace

TEST_CASE("the default joints are Fig. 5's", "[bonds][joints]") { CHECK(law.joints == NormalJoints::fig5); }

TEST_CASE("Fig. 5: an unbonded pair opening fast is not pulled, the linear law pulls it", "[bonds][joints]") {
    // delta = 3e-6 m opening at 0.1 m/s: k_np delta - eta_n vn = 2.7 - 20.347 = -17.647 N (eq. 2).
    // (The law does not tell a broken bond from a pair never bonded: both are unbonded.)
    double es = 0.0;
    bool intact = false;
    const PairForce linear = pair_force(law_with(NormalJoints::linear), {3e-6, sum_r, 0.1, 0.0}, dt, es, intact);
    CHECK(linear.fn_N == Approx(2.7 - 0.1 * eta_n).epsilon(1e-12));
    CHECK(linear.fn_N == Approx(-17.647).margin(1e-3));
    CHECK(linear.cn_Ns_per_m == eta_n);
    es = 0.0;
    const PairForce fig5 = pair_force(law_with(NormalJoints::fig5), {3e-6, sum_r, 0.1, 0.0}, dt, es, intact);
    CHECK(fig5.fn_N == 0.0);
    CHECK_FALSE(std::signbit(fig5.fn_N));
    CHECK(fig5.cn_Ns_per_m == 0.0);  // held at the joint: no dashpot for the implicit scheme
    CHECK_FALSE(intact);
    // Where the spring outweighs the dashpot the two agree: 2.7 - 2.0347 = 0.665 N.
    for (const NormalJoints joints : {NormalJoints::fig5, NormalJoints::linear}) {
        double es = 0.0;
        bool intact = false;
        const PairForce f = pair_force(law_with(joints), {3e-6, sum_r, 0.01, 0.0}, dt, es, intact);
        CHECK(f.fn_N == Approx(2.7 - 0.01 * eta_n).epsilon(1e-12));
        CHECK(f.cn_Ns_per_m == eta_n);
    }
}

TEST_CASE("Fig. 5: an unbonded pair's normal force is never negative", "[bonds][joints]") {
    const LawParams fig5 = law_with(NormalJoints::fig5), linear = law_with(NormalJoints::linear);
    int pulls_under_linear = 0;
    for (const double delta : {1e-7, 3e-6, 1e-5, 5e-5})
        for (const double vn : {-0.5, -0.1, 0.0, 0.01, 0.1, 0.5}) {
            double es = 0.0, es_linear = 0.0;
            bool intact = false;
            const PairForce f = pair_force(fig5, {delta, sum_r, vn, 0.0}, dt, es, intact);
            const PairForce g = pair_force(linear, {delta, sum_r, vn, 0.0}, dt, es_linear, intact);
            INFO("delta " << delta << " vn " << vn);
            CHECK(f.fn_N >= 0.0);
            CHECK(f.fn_N == std::max(0.0, g.fn_N));  // max(0, eq. 2)
            CHECK(f.cn_Ns_per_m == (g.fn_N < 0.0 ? 0.0 : eta_n));
            pulls_under_linear += g.fn_N < 0.0;
        }
    CHECK(pulls_under_linear > 0);
}

TEST_CASE("Fig. 5: a wall or a tool does not pull a disc leaving it", "[bonds][joints]") {
    const LawParams wall = rigid_law(testing::paper_soil_scenario(), 50.9);
    REQUIRE(wall.joints == NormalJoints::fig5);
    double es = 0.0;
    const PairForce f = frictional_contact(wall, {3e-6, 0.0035, 0.1, 0.0}, dt, es);
    CHECK(f.fn_N == 0.0);
    CHECK(f.cn_Ns_per_m == 0.0);
    Scenario s = testing::paper_soil_scenario();
    s.contact.joints = NormalJoints::linear;
    es = 0.0;
    const PairForce g = frictional_contact(rigid_law(s, 50.9), {3e-6, 0.0035, 0.1, 0.0}, dt, es);
    CHECK(g.fn_N == Approx(2.7 - 0.1 * eta_n).epsilon(1e-12));
}

TEST_CASE("Fig. 5: an intact bond's compression branch does not pull, its tension branch does not push",
          "[bonds][joints]") {
    const LawParams fig5 = law_with(NormalJoints::fig5), linear = law_with(NormalJoints::linear);
    {  // Compressed by 3e-6 m, opening at 0.1 m/s: eq. 2 gives -17.647 N.
        double es = 0.0;
        bool intact = true;
        const PairForce f = pair_force(fig5, {3e-6, sum_r, 0.1, 0.0}, dt, es, intact);
        CHECK(f.fn_N == 0.0);
        CHECK(f.cn_Ns_per_m == 0.0);
        CHECK(intact);
        es = 0.0;
        const PairForce g = pair_force(linear, {3e-6, sum_r, 0.1, 0.0}, dt, es, intact);
        CHECK(g.fn_N == Approx(2.7 - 0.1 * eta_n).epsilon(1e-12));
        CHECK(g.cn_Ns_per_m == eta_n);
    }
    {  // Opened by 1e-5 m, closing at 0.1 m/s: eq. 3 gives -6.75 + 17.621 = +10.871 N, a push.
        double es = 0.0;
        bool intact = true;
        const PairForce f = pair_force(fig5, {-1e-5, sum_r, -0.1, 0.0}, dt, es, intact);
        CHECK(f.fn_N == 0.0);
        CHECK(f.cn_Ns_per_m == 0.0);
        CHECK(intact);
        es = 0.0;
        const PairForce g = pair_force(linear, {-1e-5, sum_r, -0.1, 0.0}, dt, es, intact);
        CHECK(g.fn_N == Approx(-6.75 + 0.1 * eta_t).epsilon(1e-12));
        CHECK(g.fn_N == Approx(10.871).margin(1e-3));
        CHECK(g.cn_Ns_per_m == eta_t);
    }
    {  // Closing slowly, 0.01 m/s: -6.75 + 1.762 N still pulls, under either.
        for (const LawParams& p : {fig5, linear}) {
            double es = 0.0;
            bool intact = true;
            const PairForce f = pair_force(p, {-1e-5, sum_r, -0.01, 0.0}, dt, es, intact);
            CHECK(f.fn_N == Approx(-6.75 + 0.01 * eta_t).epsilon(1e-12));
            CHECK(f.cn_Ns_per_m == eta_t);
        }
    }
    // Swept: an intact bond under Fig. 5 pushes only while compressed, pulls only while open.
    for (const double delta : {-3e-5, -1e-5, -1e-7, 1e-7, 3e-6, 1e-5})
        for (const double vn : {-0.5, -0.1, 0.0, 0.1, 0.5}) {
            double es = 0.0;
            bool intact = true;
            const PairForce f = pair_force(fig5, {delta, sum_r, vn, 0.0}, dt, es, intact);
            INFO("delta " << delta << " vn " << vn);
            REQUIRE(intact);
            if (delta > 0.0)
                CHECK(f.fn_N >= 0.0);
            else
                CHECK(f.fn_N <= 0.0);
        }
}

TEST_CASE("Fig. 5: the Coulomb limits still take the spring force e_n", "[bonds][joints]") {
    // Sliding while the joint holds f_n at 0: eq. 10's cap is e_n tan phi = 2.7 tan(50.9 deg), as under linear.
    for (const NormalJoints joints : {NormalJoints::fig5, NormalJoints::linear}) {
        double es = 10.0;
        bool intact = false;
        const PairForce f = pair_force(law_with(joints), {3e-6, sum_r, 0.1, 0.05}, dt, es, intact);
        CHECK(f.fs_N == Approx(2.7 * testing::tan_deg(50.9)).epsilon(1e-12));
        CHECK(es == f.fs_N);
    }
}
