// Surface heave: the rise of the highest disc top per 1 cm bin over the zone.
#include <catch2/catch.hpp>

#include "constructed_bed.hpp"
#include "metrics/cell_grid.hpp"
#include "metrics/failure_metrics.hpp"
#include "metrics/surface_heave.hpp"

using namespace soilbin;
using namespace soilbin::metrics;

TEST_CASE("the heave is the rise of the surface over the zone's columns only", "[metrics][heave]") {
    MetricsInput in = test::lattice_bed();
    in.tools = {test::shank()};
    test::break_where(in, [](Vec2 p) { return p.x > -0.02 && p.x < 0.02 && p.y > 0.10; });  // columns x in [-2, 2) cm
    // Every disc over the zone rises 1 cm, those in [1, 2) cm 2 cm; those outside the zone 3 cm.
    for (Vec2& c : in.final.centre_m) {
        if (c.x > -0.02 && c.x < 0.01)
            c.y += 0.01;
        else if (c.x > 0.01 && c.x < 0.02)
            c.y += 0.02;
        else
            c.y += 0.03;
    }
    const nlohmann::json m = failure_metrics(in);
    const auto& h = m["surface_heave_m"][0];
    CHECK(h["profile"]["x_m"].size() == 4);
    CHECK(h["profile"]["x_m"][0].get<double>() == Approx(-0.015));
    CHECK(h["max_m"].get<double>() == Approx(0.02));
    CHECK(h["mean_m"].get<double>() == Approx((3 * 0.01 + 0.02) / 4));
}

TEST_CASE("an empty zone has no heave", "[metrics][heave]") {
    MetricsInput in = test::lattice_bed();
    const CellGrid grid = grid_over(in.initial, in.final, in.bin_width_m);
    const SurfaceHeave h = surface_heave(grid, FailureZone{}, in.initial, in.final, in.bin_width_m);
    CHECK(h.x_m.empty());
    CHECK(h.max_m == 0.0);
}
