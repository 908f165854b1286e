// The reference kernel's speed comes from its lists and its two phases
// (engines/reference/reference_engine.hpp); none of it may change a number.
// Here it is held, bit for bit, to the plain engine (engines/plain/), the
// model's step as written: every bonded or touching pair in (i, j) order,
// then every wall and every tool, each disc's load summed as it comes. And
// its result must not depend on the thread count.
#include <catch2/catch.hpp>

#include <algorithm>

#include <omp.h>

#include "engines/plain/plain_engine.hpp"
#include "engines/reference/reference_engine.hpp"
#include "observers/progress.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/prepare_packing.hpp"

using namespace soilbin;

namespace {

const Scenario& small_bin() {
    static const Scenario s = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/small-bin.toml");
    return s;
}

const World& bonded_bed() {
    static const World w = [] {
        Progress quiet(false);
        return prepare_packing(small_bin(), quiet).world;
    }();
    return w;
}

// The same discs shrunk to 80% of their radii, without bonds: most listed
// pairs are apart, so the kernel sweeps only its active pairs
// (neighbour_list.hpp), chosen again as the discs fall together.
const World& loose_bed() {
    static const World w = [] {
        World loose = bonded_bed();
        loose.bonds = bonds::BondTable{};
        for (double& r : loose.discs.r_m) r *= 0.8;
        return loose;
    }();
    return w;
}

std::vector<bonds::FailureMode> modes(const World& w) {
    std::vector<bonds::FailureMode> m;
    for (std::size_t b = 0; b < w.bonds.size(); ++b) m.push_back(w.bonds.mode(static_cast<std::int32_t>(b)));
    return m;
}

// Both must agree to the last bit (vector == compares the doubles exactly).
void require_same_state(const World& a, const World& b) {
    CHECK(a.discs.x_m == b.discs.x_m);
    CHECK(a.discs.y_m == b.discs.y_m);
    CHECK(a.discs.vx_m_per_s == b.discs.vx_m_per_s);
    CHECK(a.discs.w_rad_per_s == b.discs.w_rad_per_s);
    CHECK(modes(a) == modes(b));
    REQUIRE(a.tools.size() == b.tools.size());
    for (std::size_t t = 0; t < a.tools.size(); ++t) {
        CHECK(a.tools[t].force_N.x == b.tools[t].force_N.x);
        CHECK(a.tools[t].work_on_soil_J == b.tools[t].work_on_soil_J);
    }
}

constexpr int kSteps = 600;  // 24 ms: the shank has moved and bonds have broken

}  // namespace

TEST_CASE("the reference kernel steps bit for bit as the plain engine", "[reference]") {
    omp_set_num_threads(1);
    reference::ReferenceEngine engine(small_bin(), bonded_bed());
    plain::PlainEngine plain(small_bin(), bonded_bed());
    for (int k = 0; k < kSteps; ++k) {
        engine.step();
        plain.step();
    }
    REQUIRE(engine.world().bonds.broken_total() > 0);
    require_same_state(engine.world(), plain.world());
}

// Eight threads: more than this machine's cores, and ranges shorter than the
// longest pair's reach, so a thread waits on several later ones. Then a team
// the runtime may make smaller than asked for (dynamic threads).
TEST_CASE("the reference kernel gives the same bits on 1, 2, 3 and 8 threads, and in a smaller team than asked",
          "[reference]") {
    const auto run = [](int threads, bool dynamic) {
        omp_set_num_threads(threads);
        omp_set_dynamic(dynamic);
        reference::ReferenceEngine engine(small_bin(), bonded_bed());
        for (int k = 0; k < kSteps; ++k) engine.step();
        omp_set_dynamic(0);
        omp_set_num_threads(1);
        return engine.world();
    };
    const World one = run(1, false);
    REQUIRE(one.bonds.broken_total() > 0);
    for (const int threads : {2, 3, 8}) {
        INFO(threads << " threads");
        require_same_state(run(threads, false), one);
    }
    require_same_state(run(8, true), one);
}

TEST_CASE("in a loose bed, where the kernel sweeps fewer pairs than it lists, it steps bit for bit as the plain engine",
          "[reference]") {
    plain::PlainEngine plain(small_bin(), loose_bed());
    for (int k = 0; k < kSteps; ++k) plain.step();
    for (const int threads : {1, 3}) {
        INFO(threads << " threads");
        omp_set_num_threads(threads);
        reference::ReferenceEngine engine(small_bin(), loose_bed());
        for (int k = 0; k < kSteps; ++k) engine.step();
        omp_set_num_threads(1);
        const nlohmann::json details = engine.details();
        REQUIRE(details["active_pairs"].get<std::size_t>() < details["listed_pairs"].get<std::size_t>());
        // Refreshed between rebuilds (each rebuild counts one).
        REQUIRE(details["active_pair_refreshes"].get<int>() > details["neighbour_list_builds"].get<int>() + 2);
        REQUIRE(engine.world().touching_pairs > 0);
        CHECK(engine.world().touching_pairs == plain.world().touching_pairs);
        CHECK(engine.world().tool_contacts == plain.world().tool_contacts);
        require_same_state(engine.world(), plain.world());
    }
}

// A run keeps the discs' loads only on the steps its time series samples
// (Engine::keep_disc_loads): the steps between must move the discs as
// before and leave the loads as the last kept step left them.
TEST_CASE("a step that does not keep the discs' loads moves them bit for bit as one that does", "[reference]") {
    omp_set_num_threads(2);
    reference::ReferenceEngine keeping(small_bin(), bonded_bed()), sampling(small_bin(), bonded_bed());
    for (int k = 1; k <= kSteps; ++k) {
        const bool kept = k % 25 == 0;
        sampling.keep_disc_loads(kept);
        const Discs before = sampling.world().discs;
        keeping.step();
        sampling.step();
        const Discs &a = keeping.world().discs, &b = sampling.world().discs;
        INFO("step " << k);
        const Discs& expected = kept ? a : before;
        CHECK(b.fx_N == expected.fx_N);
        CHECK(b.fy_N == expected.fy_N);
        CHECK(b.torque_Nm == expected.torque_Nm);
    }
    omp_set_num_threads(1);
    const Discs& last = keeping.world().discs;
    CHECK(std::any_of(last.fx_N.begin(), last.fx_N.end(), [](double f) { return f != 0.0; }));
    REQUIRE(keeping.world().bonds.broken_total() > 0);
    require_same_state(sampling.world(), keeping.world());
}

// The other switches of the law and the update: the linear normal joint and
// the paper's explicit dashpots (no implicit terms summed; at a step they are
// stable at), each bit for bit.
TEST_CASE("with the linear joints or the explicit dashpots the kernel still steps bit for bit as the plain engine",
          "[reference]") {
    omp_set_num_threads(2);
    for (const std::vector<std::string>& overrides :
         {std::vector<std::string>{"contact.joints=linear"},
          std::vector<std::string>{"contact.damping=explicit", "run.dt_s=2e-5"}}) {
        INFO(overrides.front());
        const Scenario s =
            load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/small-bin.toml", overrides);
        reference::ReferenceEngine engine(s, bonded_bed());
        plain::PlainEngine plain(s, bonded_bed());
        for (int k = 0; k < kSteps; ++k) {
            engine.step();
            plain.step();
        }
        REQUIRE(engine.world().bonds.broken_total() > 0);
        require_same_state(engine.world(), plain.world());
    }
    omp_set_num_threads(1);
}
