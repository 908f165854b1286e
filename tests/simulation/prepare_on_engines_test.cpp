// A bed is prepared through the Engine interface alone: on the plain engine
// it comes out with the same bits as on the fast kernel (a lattice relaxed and
// settled, and a grown bed), bonds and their springs included.
#include <catch2/catch.hpp>

#include "observers/progress.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/prepare_packing.hpp"

using namespace soilbin;

namespace {

void require_same_bed(const World& a, const World& b) {
    CHECK(a.discs.x_m == b.discs.x_m);
    CHECK(a.discs.y_m == b.discs.y_m);
    CHECK(a.discs.r_m == b.discs.r_m);
    REQUIRE(a.bonds.size() == b.bonds.size());
    for (std::size_t k = 0; k < a.bonds.size(); ++k) {
        const auto bond = static_cast<std::int32_t>(k);
        CHECK(a.bonds.first(bond) == b.bonds.first(bond));
        CHECK(a.bonds.second(bond) == b.bonds.second(bond));
        CHECK(a.bonds.shear_spring_N(bond) == b.bonds.shear_spring_N(bond));
    }
}

}  // namespace

TEST_CASE("a bed prepared on the plain engine has the fast kernel's bits", "[plain][packing]") {
    const std::vector<std::vector<std::string>> variants = {
        {"packing.settle_s=0.1"},
        {"packing.kind=grown", "packing.fill_height_m=0.13", "packing.solid_fraction=0.8",
         "packing.grow_start_ratio=0.7", "packing.grow_s=0.02", "packing.settle_s=0.1",
         "packing.settle_friction_deg=50.9"}};
    for (const auto& overrides : variants) {
        INFO(overrides.front());
        const Scenario s =
            load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/small-bin.toml", overrides);
        Progress quiet(false);
        const PreparedPacking fast = prepare_packing(s, quiet, "reference");
        const PreparedPacking plain = prepare_packing(s, quiet, "plain");
        REQUIRE(fast.report.bonds_installed > 500);
        CHECK(plain.report.bonds_installed == fast.report.bonds_installed);
        CHECK(plain.report.settle_steps == fast.report.settle_steps);
        require_same_bed(plain.world, fast.world);
    }
}

TEST_CASE("the Box2D hybrid steps runs only: it refuses to prepare a bed", "[box2d][packing]") {
    const Scenario s = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/small-bin.toml");
    Progress quiet(false);
    CHECK_THROWS_WITH(prepare_packing(s, quiet, "box2d"), Catch::Contains("reference or plain"));
}
