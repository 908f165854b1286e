// Teaching demos 4 and 5 (docs/tutorials/04-, 05-): a blade and a shank in a
// bonded bed, run shorter than the tutorials' runs, against what their pages
// tell a student to see.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "teaching/teaching_runs.hpp"

using namespace soilbin;

namespace {

struct Count {
    int broken = 0, total = 0;
    double fraction() const { return total ? static_cast<double>(broken) / total : 0.0; }
};

template <class Inside>
Count count(const std::vector<testing::BondAtBonding>& bonds, Inside inside) {
    Count c;
    for (const auto& b : bonds) {
        if (!inside(b.x_m, b.y_m)) continue;
        ++c.total;
        c.broken += b.broken ? 1 : 0;
    }
    return c;
}

}  // namespace

TEST_CASE("demo 4: bonds break ahead of the blade, and its draught is positive and bounded", "[teaching]") {
    // Half the tutorial's run: the blade's tip goes from x = -0.12 to -0.06 m, 4 cm deep.
    const auto results = testing::run_demo(
        testing::teaching_scenario("04-blade-cutting.toml", {"run.duration_s=0.4", "run.snapshots_s=[0.0,0.4]"}), "04");
    const auto summary = testing::read_summary(results);
    const auto& blade = summary["tools"][0];
    // Mean draught = work on the soil / distance travelled (0.06 m).
    const double mean_draught_N = blade["work_on_soil_J"].get<double>() / 0.06;
    CHECK(mean_draught_N > 10.0);
    // Bounded by Rankine's passive force on a 4 cm wall, 2 c d sqrt(K_p) +
    // gamma d^2 K_p / 2, with the bed's cohesion c = C / d_1 = 8.2 kN/m (the
    // paper's own C = c a b, section 2.5) and K_p = tan^2(45 + phi/2) = 7.9:
    // 1.9 kN (the tutorial's estimate; the bonds break in tension at 23.6 N,
    // far below C, so the real draught is much less).
    CHECK(blade["peak_abs_fx_N"].get<double>() < 2000.0);
    CHECK(mean_draught_N < 500.0);

    const auto bonds = testing::bonds_at_bonding(results);
    // Ahead of the blade's final tip, above its depth, against the soil far ahead and behind its start.
    const Count ahead = count(bonds, [](double x, double y) { return x > -0.06 && x < 0.0 && y > -0.04; });
    const Count far_ahead = count(bonds, [](double x, double) { return x > 0.06; });
    const Count behind = count(bonds, [](double x, double) { return x < -0.16; });
    CHECK(ahead.total > 30);
    CHECK(ahead.fraction() > 0.25);
    CHECK(far_ahead.fraction() < 0.06);
    CHECK(behind.broken == 0);
    CHECK(summary["bonds_broken"]["tensile"].get<int>() > 5 * summary["bonds_broken"]["shear_compression"].get<int>());
}

TEST_CASE("demo 5: the shank's cracks start near its tip and run up towards the surface", "[teaching]") {
    // Two of the tutorial's four cycles, over four seeds: one bed cracks in
    // its own way (a crack may run down to the floor), the seeds together
    // show the pattern.
    const double tip_x = -0.02, tip_y = -0.10;  // the arc's lowest point
    Count above, below, near_surface;
    for (const int seed : {1, 2, 3, 4}) {
        const auto results = testing::run_demo(
            testing::teaching_scenario(
                "05-subsoiler-shank.toml",
                {"run.duration_s=0.154", "run.snapshots_s=[0.0,0.154]", "run.seed=" + std::to_string(seed)}),
            "05");
        const auto bonds = testing::bonds_at_bonding(results);
        const auto add = [](Count& total, const Count& c) { total.broken += c.broken, total.total += c.total; };
        add(above, count(bonds, [&](double, double y) { return y > tip_y; }));
        add(below, count(bonds, [&](double, double y) { return y < tip_y - 0.005; }));
        // By the end the cracks reach the top 2 cm of the bed beside the shank.
        add(near_surface, count(bonds, [&](double x, double y) { return x > tip_x && x < 0.10 && y > -0.02; }));
        // In each bed the first ten failures lie within 5 cm of the tip (the median of their distances).
        std::vector<testing::BondAtBonding> broken;
        std::copy_if(bonds.begin(), bonds.end(), std::back_inserter(broken), [](const auto& b) { return b.broken; });
        std::sort(broken.begin(), broken.end(),
                  [](const auto& a, const auto& b) { return a.failure_time_s < b.failure_time_s; });
        REQUIRE(broken.size() >= 10);
        std::vector<double> distance;
        for (int k = 0; k < 10; ++k) distance.push_back(std::hypot(broken[k].x_m - tip_x, broken[k].y_m - tip_y));
        std::nth_element(distance.begin(), distance.begin() + 5, distance.end());
        INFO("seed " << seed);
        CHECK(distance[5] < 0.05);
    }
    CHECK(above.broken > 200);
    CHECK(above.broken > 5 * below.broken);
    CHECK(near_surface.broken > 6);
}
