// The outer failure plane is the crack through the soil on the side away from
// the tool, not the zone's edge along the tool's own face: hand-made beds with
// a leaning straight tool or a curved one, and a broken wedge between the tool
// and a straight crack from the tip whose angle is known.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "constructed_bed.hpp"
#include "metrics/failure_metrics.hpp"

using namespace soilbin;
using namespace soilbin::metrics;

namespace {

double cot_deg(double deg) { return 1.0 / std::tan(deg * std::numbers::pi / 180.0); }

// Counter-clockwise, whichever order the vertices came in.
std::vector<Vec2> ccw(std::vector<Vec2> v) {
    double area2 = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k)
        area2 += v[k].x * v[(k + 1) % v.size()].y - v[(k + 1) % v.size()].x * v[k].y;
    if (area2 < 0.0) std::reverse(v.begin(), v.end());
    return v;
}

// A straight bar 1 cm wide at its flat bottom (y = 0.10 m, from x = -1 cm to 0),
// leaning over the left at face_deg: its right face runs from (0, 0.10) up and
// left to y = 0.10 + rise, out of the bed. side = -1 mirrors it (x -> -x).
ToolAtStart leaning_tool(double face_deg, double side = 1.0, double rise = 0.20) {
    const double w = 0.01, run = rise * cot_deg(face_deg);
    ToolAtStart t;
    t.name = "leaning";
    t.pieces_m = {ccw({{side * -w, 0.10}, {0.0, 0.10}, {side * -run, 0.10 + rise}, {side * (-run - w), 0.10 + rise}})};
    return t;
}

// Breaks the wedge between the tool's face (face_deg, over the left; widened
// 2 cm into the tool so the zone's inner edge lies along it) and a crack from
// (0, 0.10) rising over the right at crack_deg. side = -1 mirrors it.
void break_wedge(MetricsInput& in, double face_deg, double crack_deg, double side = 1.0) {
    test::break_where(in, [=](Vec2 p) {
        const double x = side * p.x, dy = p.y - 0.10;
        return dy > 0.0 && x < dy * cot_deg(crack_deg) && x > -dy * cot_deg(face_deg) - 0.02;
    });
}

}  // namespace

TEST_CASE("a tool leaning at 30 degrees and a crack at 45: the outer plane is the crack's 45",
          "[metrics][plane][outer]") {
    MetricsInput in = test::lattice_bed();
    in.tools = {leaning_tool(30.0)};
    break_wedge(in, 30.0, 45.0);
    const nlohmann::json plane = failure_metrics(in)["failure_plane_angle_deg"][0];
    // The tool's edge of the zone reaches farther from the tip (cot 30 > cot 45),
    // which is what the earlier rule took: the tool's 30 degrees.
    CHECK(plane["tool_side"] == "left");
    CHECK(plane["outer_side"] == "right");
    CHECK(plane["angle_deg"].get<double>() == Approx(45.0).margin(1.0));
    CHECK(plane["inner_deg"].get<double>() == Approx(30.0).margin(2.0));
    // It widens away from the tool: 1 m out per metre of rise at 45 degrees.
    CHECK(plane["outer_widening_per_rise"].get<double>() == Approx(1.0).margin(0.05));
}

TEST_CASE("a tool face at 80 degrees and a crack at 50: the outer plane is 50", "[metrics][plane][outer]") {
    MetricsInput in = test::lattice_bed();
    in.tools = {leaning_tool(80.0)};
    break_wedge(in, 80.0, 50.0);
    const nlohmann::json plane = failure_metrics(in)["failure_plane_angle_deg"][0];
    CHECK(plane["outer_side"] == "right");
    CHECK(plane["angle_deg"].get<double>() == Approx(50.0).margin(1.0));
    CHECK(plane["inner_deg"].get<double>() == Approx(80.0).margin(2.0));
}

TEST_CASE("a crack leaning back over the tool is followed up to the surface, its widening negative",
          "[metrics][plane][outer]") {
    MetricsInput in = test::lattice_bed();
    in.tools = {leaning_tool(30.0)};
    // From the tip at 80 degrees, but over the left, towards the tool: x = -cot 80 dy.
    test::break_where(in, [](Vec2 p) {
        const double dy = p.y - 0.10;
        return dy > 0.0 && p.x < -dy * cot_deg(80.0) + 0.001 && p.x > -dy * cot_deg(30.0) - 0.02;
    });
    const nlohmann::json plane = failure_metrics(in)["failure_plane_angle_deg"][0];
    CHECK(plane["outer_side"] == "right");
    // A steep crack is sampled by 1 cm rows on an 8 mm lattice, whose rows
    // step 1-2 degrees off the line: the fit gives 78.3 degrees.
    CHECK(plane["angle_deg"].get<double>() == Approx(80.0).margin(2.5));
    CHECK(plane["outer_widening_per_rise"].get<double>() == Approx(-cot_deg(80.0)).margin(0.05));
    // Measured on the outer side, a crack leaning back reads beyond 90 degrees: 180 - 80.
    CHECK(plane["enclosing_deg"].get<double>() == Approx(100.0).margin(3.0));
}

TEST_CASE("mirrored, a tool leaning over the right reads its crack on the left", "[metrics][plane][outer]") {
    MetricsInput in = test::lattice_bed();
    in.tools = {leaning_tool(30.0, -1.0)};
    break_wedge(in, 30.0, 45.0, -1.0);
    const nlohmann::json plane = failure_metrics(in)["failure_plane_angle_deg"][0];
    CHECK(plane["tool_side"] == "right");
    CHECK(plane["outer_side"] == "left");
    CHECK(plane["angle_deg"].get<double>() == Approx(45.0).margin(1.0));
    CHECK(plane["left_deg"] == plane["angle_deg"]);
    CHECK(plane["outer_widening_per_rise"].get<double>() == Approx(1.0).margin(0.05));
}

TEST_CASE("a curved shank: the plane is the 70 degree crack, not the arc of the shank's face",
          "[metrics][plane][outer]") {
    MetricsInput in = test::lattice_bed();
    // A quarter ring (radius 0.10 m, 1 cm thick) about (0, 0.20) from its tip
    // at (0, 0.10) round to the surface at x = -0.10, concave side up and right,
    // in 8 convex pieces as the scenario's arcs are.
    const Vec2 c{0.0, 0.20};
    const double r = 0.10, t = 0.01;
    ToolAtStart tool;
    tool.name = "curved";
    for (int k = 0; k < 8; ++k) {
        const double a0 = std::numbers::pi * (1.0 + 0.0625 * k), a1 = std::numbers::pi * (1.0 + 0.0625 * (k + 1));
        auto at = [&](double rr, double a) { return c + Vec2{rr * std::cos(a), rr * std::sin(a)}; };
        tool.pieces_m.push_back(ccw({at(r, a0), at(r + t, a0), at(r + t, a1), at(r, a1)}));
    }
    in.tools = {tool};
    // Broken: inside the ring (and 1 cm into it) up to the crack from the tip at 70 degrees.
    test::break_where(in, [&](Vec2 p) {
        const Vec2 d = p - c;
        return p.y > 0.10 && std::hypot(d.x, d.y) < r + 0.01 && p.x < (p.y - 0.10) * cot_deg(70.0);
    });
    const nlohmann::json plane = failure_metrics(in)["failure_plane_angle_deg"][0];
    CHECK(plane["outer_side"] == "right");
    CHECK(plane["angle_deg"].get<double>() == Approx(70.0).margin(1.0));
    CHECK(plane["enclosing_deg"].get<double>() == Approx(70.0).margin(2.5));
    // The inner edge follows the arc, whose chord from the tip to the surface is at 45 degrees.
    CHECK(plane["inner_deg"].get<double>() < 60.0);
}

TEST_CASE("the enclosing plane of a broken wedge is the wedge's crack, on either side and at any lean",
          "[metrics][plane][outer][enclosing]") {
    // 30 rows of cells above the tip, as the paper's 30 cm working depth has:
    // the zone's cells are counted row by row, so a crack that cuts each row's
    // cells the same way is off by a share of a cell per row, which the 10
    // rows of the beds above would make several degrees.
    for (const double side : {1.0, -1.0})
        for (const double crack_deg : {45.0, 60.0, 75.0, 90.0, 100.0, 110.0}) {
            CAPTURE(side, crack_deg);
            MetricsInput in = test::lattice_bed(100, 200);  // 0.40 m deep, 0.80 m wide
            in.tools = {leaning_tool(60.0, side, 0.35)};
            // From the tool's outer corner at (0, 0.10), measured on the outer side
            // (> 90: leaning back over the tool, whose face is at 60 degrees).
            test::break_where(in, [=](Vec2 p) {
                const double x = side * p.x, dy = p.y - 0.10;
                return dy > 0.0 && x < dy * cot_deg(crack_deg) && x > -dy * cot_deg(60.0) - 0.02;
            });
            const nlohmann::json plane = failure_metrics(in)["failure_plane_angle_deg"][0];
            CHECK(plane["outer_side"] == (side > 0 ? "right" : "left"));
            CHECK(plane["enclosing_deg"].get<double>() == Approx(crack_deg).margin(1.5));
            CHECK(plane["enclosing_widening_per_rise"].get<double>() == Approx(cot_deg(crack_deg)).margin(0.05));
        }
}
