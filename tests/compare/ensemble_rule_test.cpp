// The ensemble rule of `soilbin compare --seeds`, on numbers worked by hand.
#include <catch2/catch.hpp>

#include <cmath>

#include "compare/compare_ensembles.hpp"
#include "compare/ensemble_rule.hpp"
#include "compare/student_t.hpp"

using namespace soilbin;

TEST_CASE("an ensemble's spread is its mean and sample sd", "[compare][ensemble]") {
    const Spread s = spread_of({1.0, 2.0, 3.0, 4.0});
    CHECK(s.n == 4);
    CHECK(s.mean == Approx(2.5));
    CHECK(s.sd == Approx(std::sqrt(5.0 / 3.0)));  // sum of squares 5, over n - 1
    CHECK(spread_of({7.0}).sd == 0.0);
}

TEST_CASE("a statistic passes within k sd sqrt(1/N + 1/M) plus its floor", "[compare][ensemble]") {
    // Reference 10, 12, 14, 16: mean 13, sd sqrt(20/3); one hybrid run: with k = 4 the band is
    // 4 x 2.582 x sqrt(1/4 + 1) = 11.547, plus the floor 1 + 1 % of 13 = 1.13.
    EnsembleStatistic s{"x", "-", {10.0, 12.0, 14.0, 16.0}, {25.0}, {1.0, 0.01}};
    const double k = 4.0;
    const double band = k * std::sqrt(20.0 / 3.0) * std::sqrt(1.25) + 1.13;
    const auto judge = [&](const EnsembleStatistic& st) { return soilbin::judge(st, k); };
    EnsembleVerdict v = judge(s);
    CHECK(v.tolerance == Approx(band));
    CHECK(v.difference == Approx(12.0));
    CHECK(v.pass);  // 12 <= 12.68
    s.box2d = {26.0};
    CHECK_FALSE(judge(s).pass);  // 13 > 12.68
    s.box2d = {0.0};
    CHECK_FALSE(judge(s).pass);
    // Two hybrid runs averaging 25: the band narrows to sqrt(1/4 + 1/2).
    s.box2d = {24.0, 26.0};
    v = judge(s);
    CHECK(v.tolerance == Approx(k * std::sqrt(20.0 / 3.0) * std::sqrt(0.75) + 1.13));
    CHECK_FALSE(v.pass);
    // One-sided: only the wrong side fails.
    s.box2d = {100.0};
    s.sided = Sided::higher_is_better;
    CHECK(judge(s).pass);
    s.sided = Sided::lower_is_better;
    CHECK_FALSE(judge(s).pass);
    s.box2d = {-100.0};
    CHECK(judge(s).pass);
}

TEST_CASE("Student's t matches its closed forms and its tables", "[compare][ensemble]") {
    // One degree of freedom is Cauchy: t = tan(pi (p - 1/2)); two: t = (2p - 1) / sqrt(2 p (1 - p)).
    for (const double p : {0.6, 0.975, 0.999}) {
        CHECK(student_t_quantile(p, 1.0) == Approx(std::tan(M_PI * (p - 0.5))).epsilon(1e-9));
        CHECK(student_t_quantile(p, 2.0) == Approx((2 * p - 1) / std::sqrt(2 * p * (1 - p))).epsilon(1e-9));
        CHECK(student_t_cdf(student_t_quantile(p, 5.0), 5.0) == Approx(p).epsilon(1e-12));
    }
    // The tables' values: 3.182 (3 dof, 97.5 %), 3.499 (7, 99.5 %), 10.215 (3, 99.9 %); the normal's 1.960.
    CHECK(student_t_quantile(0.975, 3.0) == Approx(3.18245).epsilon(1e-5));
    CHECK(student_t_quantile(0.995, 7.0) == Approx(3.49948).epsilon(1e-5));
    CHECK(student_t_quantile(0.999, 3.0) == Approx(10.2145).epsilon(1e-5));
    CHECK(student_t_quantile(0.975, 1e7) == Approx(1.95996).epsilon(1e-5));
    CHECK(student_t_cdf(-1.0, 4.0) == Approx(1.0 - student_t_cdf(1.0, 4.0)));
}

TEST_CASE("k is Student's t at a 5 % false fail over the judged statistics", "[compare][ensemble]") {
    // 4 members, 20 statistics: p = 1 - 0.05 / 40 on 3 dof; 8 members: 7 dof.
    CHECK(spread_multiplier(4, 20) == Approx(student_t_quantile(1.0 - 0.00125, 3.0)));
    CHECK(spread_multiplier(4, 20) == Approx(9.465).epsilon(1e-3));
    CHECK(spread_multiplier(8, 20) == Approx(4.595).epsilon(1e-3));
    // More members narrow the band; more statistics widen it.
    CHECK(spread_multiplier(16, 20) < spread_multiplier(8, 20));
    CHECK(spread_multiplier(8, 26) > spread_multiplier(8, 20));
    CHECK_THROWS(spread_multiplier(1, 20));
}

TEST_CASE("a statistic the chaos leaves alone is judged by its floor", "[compare][ensemble]") {
    EnsembleStatistic s{"first_failure_time", "s", {0.0123, 0.0123, 0.0123}, {0.0128}, {0.001, 0.0}};
    const auto judge = [](const EnsembleStatistic& st) { return soilbin::judge(st, 9.5); };
    CHECK(judge(s).tolerance == Approx(0.001));
    CHECK(judge(s).pass);
    s.box2d = {0.0135};
    CHECK_FALSE(judge(s).pass);
}

TEST_CASE("a perturbed start moves each disc by at most the amplitude, differently per member", "[compare][ensemble]") {
    World bed;
    for (int k = 0; k < 200; ++k) bed.discs.add({0.01 * k, -0.1}, 0.004, 0.03, 0);
    const World a = perturbed_start(bed, 1, 6e-8), b = perturbed_start(bed, 2, 6e-8),
                a2 = perturbed_start(bed, 1, 6e-8);
    double largest = 0.0, differ = 0.0;
    for (std::size_t k = 0; k < bed.discs.size(); ++k) {
        largest = std::max(
            {largest, std::fabs(a.discs.x_m[k] - bed.discs.x_m[k]), std::fabs(a.discs.y_m[k] - bed.discs.y_m[k])});
        differ += std::fabs(a.discs.x_m[k] - b.discs.x_m[k]);
    }
    CHECK(largest <= 6e-8);
    CHECK(largest > 5e-8);  // 400 draws reach near the amplitude
    CHECK(differ > 0.0);
    CHECK(a.discs.x_m == a2.discs.x_m);  // a member's draw is fixed
}
