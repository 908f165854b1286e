// The measured pitfall of the paper's values (docs/numerics.md): explicit
// dashpots make the same-spin mode of a densely packed disc unstable at
// dt = 4e-5 s. The per-disc implicit update must keep a bed at rest.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "engines/common/close_pairs.hpp"
#include "engines/reference/reference_engine.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/prepare_packing.hpp"
#include "support/paper_soil.hpp"

using namespace soilbin;

namespace {

// A close-packed patch of 7 mm discs barely overlapping (six contacts each
// inside the patch), all bonded, each spun by a tiny alternating amount.
double max_spin_after(DampingScheme scheme, int steps) {
    Scenario s = testing::paper_soil_scenario();
    s.contact.damping = scheme;
    World w;
    const double spacing = 0.007 - 1e-9;  // touching: bonded, yet no spring loaded
    for (int row = 0; row < 12; ++row)
        for (int col = 0; col < 12; ++col)
            testing::add_small_disc(w, {(col + 0.5 * (row % 2)) * spacing, row * spacing * std::sqrt(3.0) / 2});
    for (std::size_t k = 0; k < w.discs.size(); ++k) w.discs.w_rad_per_s[k] = (k % 2 ? 1e-3 : -1e-3);
    REQUIRE(install_bonds(w, {}) > 300);
    reference::ReferenceEngine engine(s, std::move(w));
    for (int k = 0; k < steps; ++k) engine.step();
    const auto& spin = engine.world().discs.w_rad_per_s;
    return std::fabs(
        *std::max_element(spin.begin(), spin.end(), [](double a, double b) { return std::fabs(a) < std::fabs(b); }));
}

double max_of(const std::vector<double>& a, const std::vector<double>& b) {
    double worst = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::hypot(a[k], b.empty() ? 0.0 : b[k]));
    return worst;
}

}  // namespace

TEST_CASE("explicit dashpots at Table 2's values spin a close-packed patch up, the implicit ones do not",
          "[stability]") {
    CHECK(max_spin_after(DampingScheme::explicit_paper, 60) > 1.0);      // grown over 1000-fold
    CHECK(max_spin_after(DampingScheme::implicit_per_disc, 60) < 1e-3);  // decayed
}

TEST_CASE("a settled bed with the paper's values stays at rest for a second", "[stability][slow]") {
    Scenario s = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/small-bin.toml");
    for (ToolSettings& tool : s.tools) tool.motion.kind = MotionKind::fixed;
    Progress quiet(false);
    PreparedPacking prepared = prepare_packing(s, quiet);
    const std::size_t bonds = prepared.world.bonds.size();
    REQUIRE(bonds > prepared.world.discs.size());
    reference::ReferenceEngine engine(s, std::move(prepared.world));
    const auto steps = static_cast<int>(std::llround(1.0 / s.run.dt_s));
    for (int k = 0; k < steps; ++k) engine.step();
    const Discs& d = engine.world().discs;
    CHECK(max_of(d.vx_m_per_s, d.vy_m_per_s) < 1e-3);  // m/s
    CHECK(max_of(d.w_rad_per_s, {}) < 1.0);            // rad/s
    CHECK(engine.world().bonds.intact_count() == bonds);
}
