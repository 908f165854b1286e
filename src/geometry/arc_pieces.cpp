#include "geometry/arc_pieces.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace soilbin {

namespace {

Vec2 on_circle(Vec2 centre_m, double radius_m, double angle_rad) {
    return {centre_m.x + radius_m * std::cos(angle_rad), centre_m.y + radius_m * std::sin(angle_rad)};
}

void check_arguments(double radius_m, double thickness_m, double start_deg, double end_deg, int segments) {
    auto fail = [](const std::string& why) { throw std::invalid_argument("arc_pieces: " + why); };
    if (!(radius_m > 0.0)) fail("radius must be > 0");
    if (!(thickness_m > 0.0 && thickness_m < 2.0 * radius_m)) fail("thickness must be in (0, 2 radius)");
    if (segments < 1) fail("segments must be >= 1");
    const double sweep_deg = std::abs(end_deg - start_deg);
    if (!(sweep_deg > 0.0 && sweep_deg <= 360.0)) fail("|end - start| must be in (0, 360] degrees");
    if (!(sweep_deg / segments < 180.0)) fail("each segment must span less than 180 degrees");
}

}  // namespace

std::vector<ConvexPiece> arc_pieces(Vec2 centre_m, double radius_m, double thickness_m, double start_deg,
                                    double end_deg, int segments) {
    check_arguments(radius_m, thickness_m, start_deg, end_deg, segments);
    const double inner_m = radius_m - 0.5 * thickness_m;
    const double outer_m = radius_m + 0.5 * thickness_m;
    const double to_rad = std::numbers::pi / 180.0;
    // Each θk from its own index, not by accumulating a step, so that the last
    // piece ends exactly at end_deg.
    auto angle_rad = [&](int k) { return to_rad * (start_deg + (end_deg - start_deg) * k / segments); };

    std::vector<ConvexPiece> pieces;
    pieces.reserve(static_cast<std::size_t>(segments));
    for (int k = 0; k < segments; ++k) {
        const double a0 = angle_rad(k);
        const double a1 = angle_rad(k + 1);
        ConvexPiece piece;
        // Sweeping counter-clockwise (end > start), inner(θk) -> inner(θk+1)
        // keeps the piece on the right: that order is clockwise, so reverse it.
        if (end_deg > start_deg) {
            piece.vertices_m = {on_circle(centre_m, outer_m, a0), on_circle(centre_m, outer_m, a1),
                                on_circle(centre_m, inner_m, a1), on_circle(centre_m, inner_m, a0)};
        } else {
            piece.vertices_m = {on_circle(centre_m, inner_m, a0), on_circle(centre_m, inner_m, a1),
                                on_circle(centre_m, outer_m, a1), on_circle(centre_m, outer_m, a0)};
        }
        pieces.push_back(std::move(piece));
    }
    return pieces;
}

}  // namespace soilbin
