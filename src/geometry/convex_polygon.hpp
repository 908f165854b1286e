#pragma once
// Distance from a point (a disc centre) to a convex polygon (one piece of a tool).
#include <span>

#include "geometry/box.hpp"
#include "geometry/vec2.hpp"
#include "scenario/scenario.hpp"

namespace soilbin {

struct SurfaceContact {
    double gap_m = 0.0;  // signed distance centre -> boundary: > 0 outside, < 0 inside
    Vec2 n{};            // unit vector from the centre towards the body (the contact normal)
};

// `offset_m` translates the piece from its nominal position.
SurfaceContact closest_surface(std::span<const Vec2> vertices_ccw, Vec2 offset_m, Vec2 point_m);

Box bounding_box(std::span<const Vec2> vertices);
double polygon_area_m2(std::span<const Vec2> vertices_ccw);  // > 0 for counter-clockwise
bool is_convex_ccw(std::span<const Vec2> vertices);

}  // namespace soilbin
