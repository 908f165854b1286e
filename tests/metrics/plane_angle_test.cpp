// The failure plane: a line fitted to the outer boundary of the zone.
#include <catch2/catch.hpp>

#include <cmath>

#include "constructed_bed.hpp"
#include "metrics/failure_metrics.hpp"
#include "metrics/plane_angle.hpp"

using namespace soilbin;
using namespace soilbin::metrics;

TEST_CASE("the line fit gives the angle to the horizontal", "[metrics][plane]") {
    CHECK(*line_angle_to_horizontal_deg({{0, 0}, {1, 1}, {2, 2}}) == Approx(45.0));
    CHECK(*line_angle_to_horizontal_deg({{0, 0}, {-1, 1}, {-2, 2}}) == Approx(45.0));
    CHECK(*line_angle_to_horizontal_deg({{0.3, 0}, {0.3, 1}}) == Approx(90.0));
    CHECK(*line_angle_to_horizontal_deg({{0, 0}, {1, std::sqrt(3.0)}}) == Approx(60.0));
    CHECK_FALSE(line_angle_to_horizontal_deg({{0, 0}, {1, 0}}).has_value());
}

TEST_CASE("a break pattern along 45 degree lines from the tip gives 45 +/- 1 degrees", "[metrics][plane]") {
    MetricsInput in = test::lattice_bed();
    in.tools = {test::shank()};
    // A V opening at 45 degrees from the shank's tip (0.10 m deep) to the surface on both sides.
    test::break_where(in, [](Vec2 p) { return p.y > 0.10 && std::abs(p.x) < 0.005 + (p.y - 0.10); });
    const nlohmann::json m = failure_metrics(in);
    const auto& plane = m["failure_plane_angle_deg"][0];
    CHECK(plane["angle_deg"].get<double>() == Approx(45.0).margin(1.0));
    CHECK(plane["left_deg"].get<double>() == Approx(45.0).margin(1.0));
    CHECK(plane["right_deg"].get<double>() == Approx(45.0).margin(1.0));
    // The V's area: 0.01 m wide at the tip, 0.21 m at the surface 0.10 m above: 0.011 m^2.
    CHECK(m["failure_zones"][0]["area_m2"].get<double>() == Approx(0.011).epsilon(0.1));
}

TEST_CASE("a one-sided 60 degree crack is read on its side", "[metrics][plane]") {
    MetricsInput in = test::lattice_bed();
    in.tools = {test::shank()};
    const double cot60 = 1.0 / std::sqrt(3.0);
    test::break_where(in, [&](Vec2 p) { return p.y > 0.10 && p.x > -0.01 && p.x < 0.005 + cot60 * (p.y - 0.10); });
    const nlohmann::json m = failure_metrics(in);
    CHECK(m["failure_plane_angle_deg"][0]["angle_deg"].get<double>() == Approx(60.0).margin(2.0));
}
