#pragma once
// The failure plane of a tool: a straight line fitted through the broken bonds
// on the outer boundary of its zone, the side away from the tool, from the
// tool tip up to the surface (docs/metrics.md).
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
    Vec2 tip_m{};
    int tool_side = 0;                          // where the tool's body lies: -1 left of the tip, +1 right, 0 over it
    std::optional<double> left_deg, right_deg;  // each side of the tip
    std::optional<double> angle_deg;            // the outer plane: the crack through the soil, away from the tool
    std::optional<double> inner_deg;            // the other side: for a tool with a side, its own track
    // dx/dy of the outer line, + away from the tool: > 0 the zone widens as it
    // rises, < 0 the crack leans back over the tool (angle_deg alone, in [0, 90], hides which).
    std::optional<double> outer_widening_per_rise;
    bool angle_is_left = false;                 // angle_deg is left_deg
    // The zone's outer boundary: in each row from the tip up, the outer edge
    // of the zone's outermost cell on the outer side, and the angle of its
    // least-squares line to the horizontal measured on that side, in (0, 180):
    // below 90 the zone widens as it rises, above 90 its edge leans back over
    // the tool. Read from the failed cells, not from single bonds, it moves
    // less from one bed to the next than angle_deg (docs/metrics.md).
    std::vector<Vec2> boundary_points_m;
    std::optional<double> boundary_deg;
    std::vector<Vec2> left_points_m, right_points_m;
    const std::vector<Vec2>& angle_points_m() const { return angle_is_left ? left_points_m : right_points_m; }
};

// The tip: the lowest vertex of the pieces (the middle of those within 1 mm of it).
Vec2 tool_tip(const std::vector<std::vector<Vec2>>& pieces_m);

// Which side of the tip the tool's body lies on: the sign of (mean x of its
// vertices - tip x), 0 when that is within one cell (a shank standing over its tip).
int tool_side(const std::vector<std::vector<Vec2>>& pieces_m, Vec2 tip_m, double cell_m);

// In each row of cells no lower than half a cell below the tip, the zone's
// broken bond farthest left and the one farthest right are the left and right
// points. For a tool over its tip (tool_side 0) each side takes only the bonds
// on its side of the tip. On a side the tool does not lie on, bonds in cells
// touching the tool are skipped, so that the crack through the soil is never
// read off the steel. The outer plane is the side opposite the tool (for a
// tool over its tip, the side whose points reach farther from the tip).
// The outer boundary is read on that side, from the zone's cells in the rows
// whose centres are no lower than the tip.
FailurePlane failure_plane(const CellGrid& grid, const FailureZone& zone,
                           const std::vector<std::vector<Vec2>>& tool_pieces_m,
                           const std::vector<Vec2>& broken_bonds_m);

}  // namespace soilbin::metrics
