#include "geometry/convex_polygon.hpp"

#include <algorithm>
#include <limits>

namespace soilbin {

SurfaceContact closest_surface(std::span<const Vec2> v, Vec2 offset_m, Vec2 p) {
    const std::size_t count = v.size();
    double best_outside_sq = std::numeric_limits<double>::infinity();
    Vec2 best_point{};
    double deepest_edge_gap = -std::numeric_limits<double>::infinity();
    Vec2 deepest_edge_normal{};
    bool inside = true;
    for (std::size_t k = 0; k < count; ++k) {
        const Vec2 a = v[k] + offset_m;
        const Vec2 b = v[k + 1 == count ? 0 : k + 1] + offset_m;  // not %: a division per edge
        const Vec2 edge = b - a;
        const double len = length(edge);
        const Vec2 outward{edge.y / len, -edge.x / len};  // right of a CCW edge
        const double side = dot(p - a, outward);
        if (side > 0.0) inside = false;
        if (side > deepest_edge_gap) {
            deepest_edge_gap = side;
            deepest_edge_normal = outward;
        }
        const double s = std::clamp(dot(p - a, edge) / (len * len), 0.0, 1.0);
        const Vec2 q = a + s * edge;
        const double d_sq = dot(q - p, q - p);
        if (d_sq < best_outside_sq) {
            best_outside_sq = d_sq;
            best_point = q;
        }
    }
    if (inside) {
        // The centre is inside: push out through the nearest edge.
        return {deepest_edge_gap, -1.0 * deepest_edge_normal};
    }
    const double gap = std::sqrt(best_outside_sq);
    return {gap, (1.0 / gap) * (best_point - p)};
}

Box bounding_box(std::span<const Vec2> vertices) {
    Box box{vertices[0], vertices[0]};
    for (const Vec2& q : vertices) {
        box.lo = {std::min(box.lo.x, q.x), std::min(box.lo.y, q.y)};
        box.hi = {std::max(box.hi.x, q.x), std::max(box.hi.y, q.y)};
    }
    return box;
}

double polygon_area_m2(std::span<const Vec2> v) {
    double twice = 0.0;
    for (std::size_t k = 0; k < v.size(); ++k) twice += cross(v[k], v[(k + 1) % v.size()]);
    return 0.5 * twice;
}

bool is_convex_ccw(std::span<const Vec2> v) {
    if (v.size() < 3) return false;
    for (std::size_t k = 0; k < v.size(); ++k) {
        const Vec2 a = v[k], b = v[(k + 1) % v.size()], c = v[(k + 2) % v.size()];
        if (cross(b - a, c - b) <= 0.0) return false;
    }
    return true;
}

}  // namespace soilbin
