#pragma once
// The failure plane of a tool: a straight line fitted through the outer
// boundary of its zone, from the tool tip up to the surface (docs/metrics.md).
#include <optional>
#include <vector>

#include "metrics/failure_zone.hpp"

namespace soilbin::metrics {

// Least squares (Eigen) of x = a + b y through the points; the angle of that
// line to the horizontal, atan(1 / |b|), in degrees (90: vertical). Empty for
// fewer than two distinct heights.
std::optional<double> line_angle_to_horizontal_deg(const std::vector<Vec2>& points_m);

// That least-squares line, x = a + b y (what the pictures draw).
struct LineXOnY {
    double a = 0.0, b = 0.0;
    double x_at(double y) const { return a + b * y; }
};
std::optional<LineXOnY> fit_x_on_y(const std::vector<Vec2>& points_m);

struct FailurePlane {
    std::optional<double> left_deg, right_deg;  // each side of the tip
    std::optional<double> angle_deg;            // the side reaching farther from the tip
    bool angle_is_left = false;                 // angle_deg is left_deg
    std::vector<Vec2> left_points_m, right_points_m;
    const std::vector<Vec2>& angle_points_m() const { return angle_is_left ? left_points_m : right_points_m; }
};

// In each row of cells at or above the tip's row, the zone cell farthest left
// of the tip and the one farthest right: their centres are that side's points.
FailurePlane failure_plane(const CellGrid& grid, const FailureZone& zone, Vec2 tip_m);

// The tip: the lowest vertex of the pieces (the middle of those within 1 mm of it).
Vec2 tool_tip(const std::vector<std::vector<Vec2>>& pieces_m);

}  // namespace soilbin::metrics
