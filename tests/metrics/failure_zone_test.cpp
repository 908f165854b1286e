// Failure zones: the 4-connected failed cells touching a tool.
#include <catch2/catch.hpp>

#include "constructed_bed.hpp"
#include "metrics/cell_grid.hpp"
#include "metrics/failure_metrics.hpp"
#include "metrics/failure_zone.hpp"

using namespace soilbin;
using namespace soilbin::metrics;

TEST_CASE("a cell fails at half its bonds broken, and only with bonds in it", "[metrics][zone]") {
    BondCounts c;
    c.total = {0, 4, 4, 4};
    c.broken = {0, 1, 2, 4};
    CHECK(failed_cells(c) == std::vector<bool>{false, false, true, true});
}

TEST_CASE("the zone of a tool is the block of broken cells around it, not a detached one", "[metrics][zone]") {
    MetricsInput in = test::lattice_bed();
    in.tools = {test::shank()};
    // 4 x 10 cells (x in [-2, 2) cm, y in [10, 20) cm) broken around the shank,
    // and a detached 2 x 2 block of cells far to the right.
    test::break_where(in, [](Vec2 p) { return p.x > -0.02 && p.x < 0.02 && p.y > 0.10; });
    test::break_where(in, [](Vec2 p) { return p.x > 0.15 && p.x < 0.17 && p.y > 0.05 && p.y < 0.07; });
    const CellGrid grid = grid_over(in.initial, in.final, in.bin_width_m);
    REQUIRE(grid.cell_m == Approx(0.01));
    REQUIRE(grid.origin_m.y == Approx(0.0));
    const BondCounts counts = count_bonds(grid, in.initial, in.bonds);
    const FailureZone zone =
        failure_zone(grid, failed_cells(counts), cells_touching(grid, in.tools[0].pieces_m), counts);
    CHECK(zone.cells.size() == 40);
    CHECK(zone.area_m2 == Approx(0.004));  // 40 cells of 1 cm^2, exact
    CHECK(zone.broken_fraction() == Approx(1.0));
    CHECK(zone.boundary.size() == 2 * 10 + 2 * 2);  // the outer ring of a 4 x 10 block

    const nlohmann::json m = failure_metrics(in);
    CHECK(m["failure_zones"][0]["area_m2"].get<double>() == Approx(0.004));
    CHECK(m["failure_zones"][0]["outline_m"].size() == 24);
    CHECK(m["failure_zones"][0]["broken_fraction"].get<double>() == Approx(1.0));
}

TEST_CASE("a tool in intact soil has an empty zone", "[metrics][zone]") {
    MetricsInput in = test::lattice_bed();
    in.tools = {test::shank()};
    const nlohmann::json m = failure_metrics(in);
    CHECK(m["failure_zones"][0]["area_m2"].get<double>() == 0.0);
    CHECK(m["failure_plane_angle_deg"][0]["angle_deg"].is_null());
    CHECK(m["undisturbed_broken_fraction"].get<double>() == 0.0);
}
