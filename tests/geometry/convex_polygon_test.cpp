#include <catch2/catch.hpp>

#include <vector>

#include "geometry/convex_polygon.hpp"
#include "geometry/rigid_surfaces.hpp"

using namespace soilbin;

namespace {
const std::vector<Vec2> unit_square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
}

TEST_CASE("distance to a convex polygon: faces, corners and inside", "[geometry]") {
    SurfaceContact s = closest_surface(unit_square, {}, {0.5, -0.25});  // below the bottom face
    CHECK(s.gap_m == Approx(0.25));
    CHECK(s.n.y == Approx(1.0));
    s = closest_surface(unit_square, {}, {1.3, 1.4});  // beyond a corner: 0.3-0.4-0.5 triangle
    CHECK(s.gap_m == Approx(0.5));
    CHECK(s.n.x == Approx(-0.6));
    CHECK(s.n.y == Approx(-0.8));
    s = closest_surface(unit_square, {}, {0.9, 0.5});  // inside, nearest the right face
    CHECK(s.gap_m == Approx(-0.1));
    CHECK(s.n.x == Approx(-1.0));                              // towards the body: the disc is pushed out through +x
    s = closest_surface(unit_square, {2.0, 0.0}, {1.5, 0.5});  // the offset moves the polygon
    CHECK(s.gap_m == Approx(0.5));
}

TEST_CASE("polygon helpers", "[geometry]") {
    CHECK(polygon_area_m2(unit_square) == Approx(1.0));
    CHECK(is_convex_ccw(unit_square));
    const std::vector<Vec2> clockwise(unit_square.rbegin(), unit_square.rend());
    CHECK_FALSE(is_convex_ccw(clockwise));
}

TEST_CASE("walls: signed distances and outward normals", "[geometry]") {
    BinSettings bin;
    bin.width_m = 1.6;
    bin.depth_m = 0.4;
    const auto walls = wall_surfaces(bin, {-0.79, -0.395});
    CHECK(walls[int(Wall::left)].gap_m == Approx(0.01));
    CHECK(walls[int(Wall::right)].gap_m == Approx(1.59));
    CHECK(walls[int(Wall::bottom)].gap_m == Approx(0.005));
    CHECK(walls[int(Wall::bottom)].n.y == -1.0);
}

TEST_CASE("a disc touching two pieces of one tool gets one contact, with the deeper piece", "[geometry]") {
    Tool tool;
    tool.settings.pieces = {ConvexPiece{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}},
                            ConvexPiece{{{1, 0}, {2, 0}, {2, 1}, {1, 1}}}};
    // Centre below the shared edge x = 1, slightly on the second piece's side.
    const auto s = tool_surface(tool, {1.01, -0.002}, 0.004);
    REQUIRE(s.has_value());
    CHECK(s->gap_m == Approx(0.002));
    CHECK_FALSE(tool_surface(tool, {0.5, -0.01}, 0.004).has_value());
}
