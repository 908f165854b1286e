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

FailurePlane failure_plane(const CellGrid& grid, const FailureZone& zone, Vec2 tip_m) {
    std::map<int, std::pair<double, double>> extent;  // row -> (leftmost x, rightmost x)
    for (std::size_t c : zone.cells) {
        const Vec2 p = grid.centre(c);
        if (p.y < tip_m.y - 0.5 * grid.cell_m) continue;
        auto [it, fresh] = extent.try_emplace(grid.row(c), p.x, p.x);
        if (!fresh) it->second = {std::min(it->second.first, p.x), std::max(it->second.second, p.x)};
    }
    FailurePlane plane;
    for (const auto& [row, lr] : extent) {
        const double y = grid.origin_m.y + (row + 0.5) * grid.cell_m;
        if (lr.first < tip_m.x) plane.left_points_m.push_back({lr.first, y});
        if (lr.second > tip_m.x) plane.right_points_m.push_back({lr.second, y});
    }
    plane.left_deg = line_angle_to_horizontal_deg(plane.left_points_m);
    plane.right_deg = line_angle_to_horizontal_deg(plane.right_points_m);
    auto reach = [&](const std::vector<Vec2>& pts) {
        double s = 0.0;
        for (const Vec2& p : pts) s += std::abs(p.x - tip_m.x);
        return pts.empty() ? 0.0 : s / static_cast<double>(pts.size());
    };
    if (plane.left_deg && (!plane.right_deg || reach(plane.left_points_m) >= reach(plane.right_points_m)))
        plane.angle_deg = plane.left_deg, plane.angle_is_left = true;
    else
        plane.angle_deg = plane.right_deg;
    return plane;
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
