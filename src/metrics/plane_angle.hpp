#pragma once
// The failure plane of a tool, on the side of its zone away from the tool, from
// the tool tip up to the surface (docs/metrics.md): a straight line fitted
// through the broken bonds on the zone's outer boundary, and the straight
// plane that encloses the zone's area with the tool's face.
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
    bool angle_is_left = false;  // angle_deg is left_deg
    // The enclosing plane (docs/metrics.md): the straight line from the
    // tool's outer corner at the tip's height (the tip itself for a pointed
    // tool) that, with the tool's track, encloses as much area on the tool's
    // outer side as the zone holds there, row by row from the tip to the
    // zone's top. The paper defines the zone as the area enclosed by the
    // failure plane and the shank's track (its Fig. 12); this inverts that.
    // An area, not an edge, it moves little from one bed to the next.
    // enclosing_deg is its angle to the horizontal measured on the outer side,
    // in (0, 180): below 90 the zone widens as it rises, above 90 the plane
    // leans back over the tool. enclosing_widening_per_rise is its dx/dy,
    // + outward; it runs from enclosing_from_m up to enclosing_top_y_m, the
    // top of the zone's highest row.
    std::optional<double> enclosing_deg, enclosing_widening_per_rise;
    Vec2 enclosing_from_m{};
    double enclosing_top_y_m = 0.0;
    std::vector<Vec2> left_points_m, right_points_m;
    const std::vector<Vec2>& angle_points_m() const { return angle_is_left ? left_points_m : right_points_m; }
};

// The tip: the lowest vertex of the pieces (the middle of those within 1 mm of it).
Vec2 tool_tip(const std::vector<std::vector<Vec2>>& pieces_m);

// The outermost x (outward = +1: largest, -1: smallest) where the horizontal
// line at y crosses the pieces (convex polygons); empty where it crosses none.
std::optional<double> outermost_x_at(const std::vector<std::vector<Vec2>>& pieces_m, double y, double outward);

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
// The enclosing plane is read on that side, from the zone's cells in the rows
// whose centres are no lower than the tip.
FailurePlane failure_plane(const CellGrid& grid, const FailureZone& zone,
                           const std::vector<std::vector<Vec2>>& tool_pieces_m,
                           const std::vector<Vec2>& broken_bonds_m);

}  // namespace soilbin::metrics
