// The hybrid's bond layer against the definitions it must meet: the pairs it
// puts through the law are exactly those Box2D's broad phase holds as
// overlapping (every pair tried), its loads are the shared law's (the plain
// engine's on the same bed), and its bits do not depend on the threads.
#include <catch2/catch.hpp>

#include <omp.h>

#include <filesystem>
#include <set>
#include <utility>

#include "engines/box2d/box2d_engine.hpp"
#include "engines/engine.hpp"
#include "observers/progress.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/prepare_packing.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {

// The cross-check bin's settled, bonded bed (1,105 discs, one shank), prepared once.
const PreparedPacking& compare_bed(const Scenario& s) {
    static const PreparedPacking bed = [&] {
        Progress quiet(false);
        return prepare_packing(s, quiet);
    }();
    return bed;
}

Scenario compare_bin() { return load_scenario(fs::path(SOILBIN_SOURCE_DIR) / "scenarios/tests/compare-bin.toml"); }

using PairSet = std::set<std::pair<std::int32_t, std::int32_t>>;

PairSet listed_pairs(const box2d::Box2dEngine& e) {
    PairSet listed;
    const box2d::DiscPairList& p = e.disc_pairs();
    for (std::size_t q = 0; q < p.size(); ++q) listed.insert({p.first()[q], p.second()[q]});
    return listed;
}

// Every disc pair tried: those whose fat AABBs overlap, and the intact bonds.
PairSet brute_force_pairs(const box2d::Box2dEngine& e) {
    PairSet expected;
    const auto n = static_cast<std::int32_t>(e.world().discs.size());
    for (std::int32_t i = 0; i < n; ++i)
        for (std::int32_t j = i + 1; j < n; ++j)
            if (e.broadphase().overlap(i, j)) expected.insert({i, j});
    const bonds::BondTable& bonds = e.world().bonds;
    for (std::size_t b = 0; b < bonds.size(); ++b)
        if (bonds.intact(static_cast<std::int32_t>(b)))
            expected.insert({bonds.first(static_cast<std::int32_t>(b)), bonds.second(static_cast<std::int32_t>(b))});
    return expected;
}

}  // namespace

TEST_CASE("the hybrid lists exactly the disc pairs whose fat AABBs overlap, and the intact bonds", "[box2d][pairs]") {
    const Scenario s = compare_bin();
    box2d::Box2dEngine engine(s, compare_bed(s).world);
    for (int step = 0; step <= 1500; ++step) {
        if (step % 300 == 0) {
            INFO("after step " << step);
            const PairSet listed = listed_pairs(engine), expected = brute_force_pairs(engine);
            CHECK(listed.size() == expected.size());
            CHECK(listed == expected);
        }
        engine.step();
    }
    // The shank has cracked the bed and moved discs on: the lists were tried on a changing bed.
    CHECK(engine.world().bonds.broken_total() > 20);
}

TEST_CASE("the hybrid's loads are the shared law's: the plain engine's on the same bed", "[box2d][law]") {
    const Scenario s = compare_bin();
    World bed = compare_bed(s).world;
    // Stir the bed, so that every term of the law (dashpots, tangential springs, spin) is at work.
    for (std::size_t k = 0; k < bed.discs.size(); ++k) {
        bed.discs.vx_m_per_s[k] = 0.05 * std::sin(1.7 * static_cast<double>(k));
        bed.discs.vy_m_per_s[k] = 0.05 * std::cos(2.3 * static_cast<double>(k));
        bed.discs.w_rad_per_s[k] = 3.0 * std::sin(0.9 * static_cast<double>(k));
    }
    const std::unique_ptr<Engine> hybrid = make_engine("box2d", s, bed), plain = make_engine("plain", s, bed);
    hybrid->step();
    plain->step();
    const Discs &h = hybrid->world().discs, &p = plain->world().discs;
    double largest_N = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) largest_N = std::max(largest_N, std::hypot(p.fx_N[k], p.fy_N[k]));
    REQUIRE(largest_N > 10.0);
    // The same terms summed in another order: equal to double rounding.
    const double tolerance_N = 1e-12 * largest_N;
    for (std::size_t k = 0; k < p.size(); ++k) {
        INFO("disc " << k);
        REQUIRE(std::abs(h.fx_N[k] - p.fx_N[k]) <= tolerance_N);
        REQUIRE(std::abs(h.fy_N[k] - p.fy_N[k]) <= tolerance_N);
        REQUIRE(std::abs(h.torque_Nm[k] - p.torque_Nm[k]) <= tolerance_N * 0.004);
    }
    CHECK(hybrid->world().touching_pairs == plain->world().touching_pairs);
    CHECK(hybrid->world().bonds.broken_total() == plain->world().bonds.broken_total());
    const Tool &ht = hybrid->world().tools[0], &pt = plain->world().tools[0];
    CHECK(ht.force_N.x == Approx(pt.force_N.x).epsilon(1e-12).margin(1e-12));
    CHECK(ht.force_N.y == Approx(pt.force_N.y).epsilon(1e-12).margin(1e-12));
}

TEST_CASE("the hybrid gives the same bits on 1 and on 2 threads", "[box2d][threads]") {
    const Scenario s = compare_bin();
    const auto run = [&](int threads) {
        omp_set_num_threads(threads);
        box2d::Box2dEngine engine(s, compare_bed(s).world);
        for (int step = 0; step < 800; ++step) engine.step();
        omp_set_num_threads(1);
        return engine.take_world();
    };
    const World one = run(1), two = run(2);
    CHECK(one.discs.x_m == two.discs.x_m);
    CHECK(one.discs.y_m == two.discs.y_m);
    CHECK(one.discs.w_rad_per_s == two.discs.w_rad_per_s);
    CHECK(one.bonds.broken_total() == two.bonds.broken_total());
    CHECK(one.tools[0].work_on_soil_J == two.tools[0].work_on_soil_J);
}

TEST_CASE("a change of Box2D's length unit by a power of two gives the same bits", "[box2d][units]") {
    // Scaling by 4 is exact in float, and the sums do not follow Box2D's
    // contact order, so only the broad phase's margin (0.1 units) changes:
    // which pairs are listed, never which touch.
    const Scenario s = compare_bin();
    const auto run = [&](double units_per_m) {
        box2d::Box2dEngine engine(s, compare_bed(s).world,
                                  box2d::UnitScale::for_length(units_per_m, -0.5 * s.bin.depth_m));
        for (int step = 0; step < 800; ++step) engine.step();
        const std::size_t listed = engine.disc_pairs().size();
        return std::pair{engine.take_world(), listed};
    };
    const auto [mm, listed_mm] = run(1000.0);
    const auto [quarter_mm, listed_quarter_mm] = run(250.0);
    CHECK(listed_quarter_mm > listed_mm);  // a wider margin lists more pairs
    CHECK(mm.discs.x_m == quarter_mm.discs.x_m);
    CHECK(mm.discs.vy_m_per_s == quarter_mm.discs.vy_m_per_s);
    CHECK(mm.discs.w_rad_per_s == quarter_mm.discs.w_rad_per_s);
    CHECK(mm.bonds.broken_total() == quarter_mm.bonds.broken_total());
    CHECK(mm.tools[0].force_N.x == quarter_mm.tools[0].force_N.x);
    CHECK(mm.tools[0].work_on_soil_J == quarter_mm.tools[0].work_on_soil_J);
}
