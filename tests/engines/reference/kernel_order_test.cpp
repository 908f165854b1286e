// The reference kernel's speed comes from its lists and its two phases
// (engines/reference/reference_engine.hpp); none of it may change a number.
// Here it is held, bit for bit, to the plainest possible step: every pair of
// discs in (i, j) order, then every wall and every tool, each disc's load
// summed as it comes. And its result must not depend on the thread count.
#include <catch2/catch.hpp>

#include <algorithm>

#include <omp.h>

#include "engines/common/disc_loads.hpp"
#include "engines/reference/reference_engine.hpp"
#include "motion/motion.hpp"
#include "observers/progress.hpp"
#include "scenario/derived.hpp"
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

// The plain serial step, O(N^2) over pairs, with the shared law path.
class BruteForceStepper {
public:
    BruteForceStepper(const Scenario& s, World w)
        : s_(s), w_(std::move(w)), n_(w_.discs.size()), loads_(true),
          pair_es_(n_ * n_, 0.0), bond_of_(n_ * n_, -1),
          wall_es_(kWallCount, std::vector<double>(n_, 0.0)),
          tool_es_(w_.tools.size(), std::vector<double>(n_, 0.0)),
          soil_(soil_law(s)), wall_(rigid_law(s, s.bin.wall_friction_deg)), tool_law_(tool_laws(s, w_.tools)) {
        for (std::size_t b = 0; b < w_.bonds.size(); ++b) {
            const std::size_t pair = w_.bonds.first(b) * n_ + w_.bonds.second(b);
            bond_of_[pair] = static_cast<std::int32_t>(b);
            pair_es_[pair] = w_.bonds.shear_spring_N(static_cast<std::int32_t>(b));  // the spring it was bonded with
        }
        start_tool_velocities(w_, s.run.dt_s);
    }

    void step() {
        Discs& d = w_.discs;
        const double dt = s_.run.dt_s;
        loads_.begin_step(d);
        clear_tool_loads(w_);
        loads_.add_body_loads(d, s_.run.gravity_m_per_s2, s_.run.global_damping_per_s);
        for (std::size_t i = 0; i < n_; ++i)
            for (std::size_t j = i + 1; j < n_; ++j)
                loads_.add_disc_pair(soil_, d, w_.bonds, static_cast<std::int32_t>(i), static_cast<std::int32_t>(j),
                                     bond_of_[i * n_ + j], pair_es_[i * n_ + j], w_.time_s, dt);
        for (std::size_t k = 0; k < n_; ++k) {
            const auto walls = wall_surfaces(s_.bin, d.position(k));
            for (int wall = 0; wall < kWallCount; ++wall) {
                if (walls[wall].gap_m >= d.r_m[k]) wall_es_[wall][k] = 0.0;
                else loads_.add_rigid(wall_, d, k, walls[wall], Vec2{}, wall_es_[wall][k], dt);
            }
        }
        for (std::size_t t = 0; t < w_.tools.size(); ++t) {
            for (std::size_t k = 0; k < n_; ++k) {
                const std::optional<SurfaceContact> c = tool_surface(w_.tools[t], d.position(k), d.r_m[k]);
                if (!c) tool_es_[t][k] = 0.0;
                else loads_.add_tool_contact(tool_law_[t], d, k, w_.tools[t], *c, tool_es_[t][k], dt);
            }
        }
        for (std::size_t k = 0; k < n_; ++k) {
            if (!d.prescribed[k]) {
                const bonds::VelocityIncrement du = loads_.increment(d, k, dt);
                d.vx_m_per_s[k] += du.dvx_m_per_s;
                d.vy_m_per_s[k] += du.dvy_m_per_s;
                d.w_rad_per_s[k] += du.dw_rad_per_s;
            }
            d.x_m[k] += dt * d.vx_m_per_s[k];
            d.y_m[k] += dt * d.vy_m_per_s[k];
            d.angle_rad[k] += dt * d.w_rad_per_s[k];
        }
        advance_tools_and_clock(w_, dt, false);
    }
    const World& world() const { return w_; }

private:
    const Scenario& s_;
    World w_;
    std::size_t n_;
    DiscLoads loads_;
    std::vector<double> pair_es_;
    std::vector<std::int32_t> bond_of_;
    std::vector<std::vector<double>> wall_es_, tool_es_;
    bonds::LawParams soil_, wall_;
    std::vector<bonds::LawParams> tool_law_;
};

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

TEST_CASE("the reference kernel steps bit for bit as a plain loop over every pair, wall and tool", "[reference]") {
    omp_set_num_threads(1);
    reference::ReferenceEngine engine(small_bin(), bonded_bed());
    BruteForceStepper plain(small_bin(), bonded_bed());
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

TEST_CASE("in a loose bed, where the kernel sweeps fewer pairs than it lists, it steps bit for bit as the plain loop",
          "[reference]") {
    BruteForceStepper plain(small_bin(), loose_bed());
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
