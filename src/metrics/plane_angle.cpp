#include "metrics/plane_angle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include <Eigen/Dense>

namespace soilbin::metrics {

std::optional<double> line_angle_to_horizontal_deg(const std::vector<Vec2>& points_m) {
    const std::optional<LineXOnY> line = fit_x_on_y(points_m);
    if (!line) return std::nullopt;
    return std::atan2(1.0, std::abs(line->b)) * 180.0 / std::numbers::pi;
}

std::optional<LineXOnY> fit_x_on_y(const std::vector<Vec2>& points_m) {
    if (points_m.size() < 2) return std::nullopt;
    bool distinct = false;
    for (const Vec2& p : points_m) distinct = distinct || p.y != points_m.front().y;
    if (!distinct) return std::nullopt;
    // [1 y_k] [a b]^T = x_k: fitting x on y keeps steep planes well posed.
    Eigen::MatrixXd A(static_cast<Eigen::Index>(points_m.size()), 2);
    Eigen::VectorXd x(static_cast<Eigen::Index>(points_m.size()));
    for (std::size_t k = 0; k < points_m.size(); ++k) {
        const auto r = static_cast<Eigen::Index>(k);
        A(r, 0) = 1.0;
        A(r, 1) = points_m[k].y;
        x(r) = points_m[k].x;
    }
    const Eigen::Vector2d ab = A.colPivHouseholderQr().solve(x);
    return LineXOnY{ab(0), ab(1)};
}

int tool_side(const std::vector<std::vector<Vec2>>& pieces_m, Vec2 tip_m, double cell_m) {
    double sum = 0.0;
    int n = 0;
    for (const auto& piece : pieces_m)
        for (Vec2 v : piece) sum += v.x, ++n;
    if (n == 0) return 0;
    const double offset = sum / n - tip_m.x;
    return offset < -cell_m ? -1 : offset > cell_m ? 1 : 0;
}

FailurePlane failure_plane(const CellGrid& grid, const FailureZone& zone,
                           const std::vector<std::vector<Vec2>>& tool_pieces_m,
                           const std::vector<Vec2>& broken_bonds_m) {
    FailurePlane plane;
    plane.tip_m = tool_tip(tool_pieces_m);
    plane.tool_side = tool_side(tool_pieces_m, plane.tip_m, grid.cell_m);
    const Vec2 tip = plane.tip_m;
    std::vector<bool> in_zone(grid.size(), false);
    for (std::size_t c : zone.cells) in_zone[c] = true;
    const std::vector<bool> at_tool = cells_touching(grid, tool_pieces_m);

    // row -> the broken bond farthest left, and farthest right. For a tool over
    // its tip each side counts only the bonds on its side of the tip; for a tool
    // with a side the whole row counts, so that a crack leaning back over the
    // tool is still followed up to the surface.
    std::map<int, std::pair<std::optional<Vec2>, std::optional<Vec2>>> extreme;
    for (const Vec2& p : broken_bonds_m) {
        const long cell = grid.cell_of(p);
        if (cell < 0 || !in_zone[static_cast<std::size_t>(cell)]) continue;
        const auto c = static_cast<std::size_t>(cell);
        if (grid.centre(c).y < tip.y - 0.5 * grid.cell_m) continue;
        auto& [left, right] = extreme[grid.row(c)];
        for (const int side : {-1, 1}) {
            if (plane.tool_side == 0 && (p.x - tip.x) * side <= 0.0) continue;
            // Away from the tool, a bond beside the steel is the tool's track, not the crack.
            if (side != plane.tool_side && at_tool[c]) continue;
            std::optional<Vec2>& far = side < 0 ? left : right;
            if (!far || (p.x - far->x) * side > 0.0) far = p;
        }
    }
    for (const auto& [row, lr] : extreme) {
        if (lr.first) plane.left_points_m.push_back(*lr.first);
        if (lr.second) plane.right_points_m.push_back(*lr.second);
    }
    plane.left_deg = line_angle_to_horizontal_deg(plane.left_points_m);
    plane.right_deg = line_angle_to_horizontal_deg(plane.right_points_m);

    if (plane.tool_side != 0) {
        plane.angle_is_left = plane.tool_side > 0;
    } else {
        auto reach = [&](const std::vector<Vec2>& pts) {
            double s = 0.0;
            for (const Vec2& p : pts) s += std::abs(p.x - tip.x);
            return pts.empty() ? 0.0 : s / static_cast<double>(pts.size());
        };
        plane.angle_is_left =
            plane.left_deg && (!plane.right_deg || reach(plane.left_points_m) >= reach(plane.right_points_m));
    }
    plane.angle_deg = plane.angle_is_left ? plane.left_deg : plane.right_deg;
    plane.inner_deg = plane.angle_is_left ? plane.right_deg : plane.left_deg;
    if (const auto line = plane.angle_deg ? fit_x_on_y(plane.angle_points_m()) : std::nullopt)
        plane.outer_widening_per_rise = plane.angle_is_left ? -line->b : line->b;

    // The enclosing plane, x = x0 + outward b (y - tip.y) from the tool's
    // outer corner at the tip's height: its area out from the tool's face over
    // the rows, sum h (outward (x0 - face) + b (y - tip.y)), equals the zone's
    // cells out from the face, sum h w.
    if (plane.angle_deg || plane.tool_side != 0) {
        const double outward = plane.angle_is_left ? -1.0 : 1.0, h = grid.cell_m;
        const double x0 = outermost_x_at(tool_pieces_m, tip.y, outward).value_or(tip.x);
        struct Row {
            double face_x = 0.0;   // where the tool's face crosses the row's centre line (x0 where it does not)
            int cells_beyond = 0;  // the zone's cells whose centre lies beyond it
        };
        std::map<int, Row> rows;
        for (const std::size_t c : zone.cells) {
            const Vec2 centre = grid.centre(c);
            if (centre.y < tip.y) continue;
            const auto [at, fresh] = rows.emplace(grid.row(c), Row{});
            Row& row = at->second;
            if (fresh) row.face_x = outermost_x_at(tool_pieces_m, centre.y, outward).value_or(x0);
            row.cells_beyond += (centre.x - row.face_x) * outward > 0.0 ? 1 : 0;
        }
        double zone_width_sum = 0.0, face_sum = 0.0, rise_sum = 0.0;
        for (const auto& [index, row] : rows) {
            const double y = grid.centre(grid.index(0, index)).y;
            zone_width_sum += row.cells_beyond * h;
            face_sum += outward * (x0 - row.face_x);
            rise_sum += y - tip.y;
            plane.enclosing_top_y_m = y + 0.5 * h;
        }
        plane.enclosing_from_m = {x0, tip.y};
        if (rows.size() >= 2 && rise_sum > 0.0) {
            const double b = (zone_width_sum - face_sum) / rise_sum;
            plane.enclosing_widening_per_rise = b;
            plane.enclosing_deg = std::atan2(1.0, b) * 180.0 / std::numbers::pi;
        }
    }
    return plane;
}

std::optional<double> outermost_x_at(const std::vector<std::vector<Vec2>>& pieces_m, double y, double outward) {
    std::optional<double> outermost;
    for (const auto& piece : pieces_m)
        for (std::size_t k = 0; k < piece.size(); ++k) {
            const Vec2 p = piece[k], q = piece[(k + 1) % piece.size()];
            if ((p.y - y) * (q.y - y) > 0.0 || p.y == q.y) continue;
            const double x = p.x + (q.x - p.x) * (y - p.y) / (q.y - p.y);
            if (!outermost || (x - *outermost) * outward > 0.0) outermost = x;
        }
    return outermost;
}

Vec2 tool_tip(const std::vector<std::vector<Vec2>>& pieces_m) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& piece : pieces_m)
        for (Vec2 v : piece) lowest = std::min(lowest, v.y);
    // A flat bottom: the middle of the vertices within 1 mm of the lowest.
    Vec2 sum{};
    int n = 0;
    for (const auto& piece : pieces_m)
        for (Vec2 v : piece)
            if (v.y < lowest + 0.001) sum += v, ++n;
    return n > 0 ? (1.0 / n) * sum : Vec2{};
}

}  // namespace soilbin::metrics
