#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "geometry/rigid_surfaces.hpp"
#include "packing/packing.hpp"
#include "simulation/prepare_packing.hpp"
#include "support/paper_soil.hpp"

using namespace soilbin;

namespace {
Scenario lattice_scenario() {
    Scenario s = testing::lattice_scenario(0.2, 0.1, 0.1, {0.25, 0.75});
    s.run.seed = 3;
    return s;
}
}  // namespace

TEST_CASE("the lattice holds the exact type fractions, inside the bin, without overlaps", "[packing]") {
    const Scenario s = lattice_scenario();
    const Discs d = lattice_packing(s);
    REQUIRE(d.size() > 300);
    const auto large = std::count(d.type.begin(), d.type.end(), 0);
    CHECK(large == std::llround(0.25 * d.size()));
    for (std::size_t k = 0; k < d.size(); ++k) {
        CHECK(std::fabs(d.x_m[k]) + d.r_m[k] <= 0.1 + 1e-12);
        CHECK(d.y_m[k] - d.r_m[k] >= -0.1 - 1e-12);
        CHECK(d.inertia_kgm2[k] == Approx(0.5 * d.m_kg[k] * d.r_m[k] * d.r_m[k]));
    }
    for (std::size_t i = 0; i + 1 < d.size(); ++i)  // neighbours in a row are the closest pairs
        if (d.y_m[i + 1] == d.y_m[i]) CHECK(d.x_m[i + 1] - d.x_m[i] >= d.r_m[i] + d.r_m[i + 1] - 1e-12);
}

TEST_CASE("the seed picks the arrangement, the same seed the same one", "[packing]") {
    Scenario s = lattice_scenario();
    const Discs a = lattice_packing(s), b = lattice_packing(s);
    CHECK(a.type == b.type);
    s.run.seed = 4;
    CHECK(lattice_packing(s).type != a.type);
}

TEST_CASE("the tools are cut out of a packing", "[packing]") {
    Scenario s = lattice_scenario();
    ToolSettings block;
    block.name = "block";
    block.pieces = {ConvexPiece{{{-0.03, -0.06}, {0.03, -0.06}, {0.03, -0.03}, {-0.03, -0.03}}}};
    s.tools = {block};
    Discs with_tool = lattice_packing(s);
    const std::size_t before = with_tool.size();
    const std::vector<Tool> tools = tools_at_start(s);
    // 6 cm x 3 cm of a lattice with 8 mm x 6.93 mm cells: about 30 sites, more with the rim.
    const std::size_t removed = remove_discs_in_tools(with_tool, tools);
    CHECK(removed >= 25);
    CHECK(removed <= 60);
    CHECK(with_tool.size() == before - removed);
    const Tool& tool = tools[0];
    for (std::size_t k = 0; k < with_tool.size(); ++k)
        CHECK_FALSE(tool_surface(tool, with_tool.position(k), with_tool.r_m[k]).has_value());
}

TEST_CASE("a packing file is read, and a radius of no element type is refused with its line", "[packing]") {
    const auto dir = std::filesystem::temp_directory_path() / "soilbin-packing-test";
    std::filesystem::create_directories(dir);
    Scenario s = testing::paper_soil_scenario();
    s.packing.file = dir / "good.csv";
    std::ofstream(s.packing.file) << "x_m,y_m,r_m\n0.0,0.0,0.0035\n0.0075,0.0,0.004\n";
    const Discs d = file_packing(s);
    REQUIRE(d.size() == 2);
    CHECK(d.m_kg[0] == 0.0230);
    CHECK(d.m_kg[1] == 0.0302);
    s.packing.file = dir / "bad.csv";
    std::ofstream(s.packing.file) << "x_m,y_m,r_m\n0.0,0.0,0.0035\n0.01,0.0,0.005\n";
    CHECK_THROWS_WITH(file_packing(s), Catch::Contains("bad.csv:3") && Catch::Contains("r_m"));
}

TEST_CASE("a lattice finer than its discs is relaxed before gravity acts", "[packing][settle]") {
    // 7.5 mm spacing: two 8 mm neighbours overlap by 0.5 mm (450 N at k_np).
    Scenario s = lattice_scenario();
    s.packing.spacing_m = 0.0075;
    s.packing.fractions = {0.5, 0.5};
    s.packing.settle_s = 0.1;
    s.packing.settle_damping_per_s = 20.0;
    s.packing.fill_height_m = 0.08;
    Progress quiet(false);
    const PreparedPacking prepared = prepare_packing(s, quiet);
    CHECK(prepared.report.initial_max_overlap_m == Approx(0.0005).margin(1e-9));
    CHECK(prepared.report.relax_steps > 0);
    // Nothing was shot out: every disc is still in the bin, below the surface.
    const Discs& d = prepared.world.discs;
    for (std::size_t k = 0; k < d.size(); ++k) {
        CHECK(std::fabs(d.x_m[k]) <= 0.1);
        CHECK(d.y_m[k] + d.r_m[k] <= 1e-9);
    }
    CHECK(prepared.report.ke_per_disc_at_bonding_J < 1e-5);
}
