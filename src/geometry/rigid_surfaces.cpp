#include "geometry/rigid_surfaces.hpp"

#include <algorithm>
#include <bit>

namespace soilbin {

std::array<SurfaceContact, kWallCount> wall_surfaces(const BinSettings& bin, Vec2 c) {
    const double half = 0.5 * bin.width_m;
    return {SurfaceContact{c.x + half, {-1.0, 0.0}}, SurfaceContact{half - c.x, {1.0, 0.0}},
            SurfaceContact{c.y + bin.depth_m, {0.0, -1.0}}};
}

std::optional<SurfaceContact> tool_surface(const Tool& tool, Vec2 centre_m, double radius_m, std::uint64_t maybe_near) {
    std::optional<SurfaceContact> best;
    const std::size_t pieces = tool.settings.pieces.size();
    const bool boxed = tool.piece_boxes_m.size() == pieces;
    const Vec2 nominal_centre = centre_m - tool.offset_m;
    const auto consider = [&](std::size_t k) {
        if (boxed && !tool.piece_boxes_m[k].near(nominal_centre, radius_m)) return;
        const SurfaceContact s = closest_surface(tool.settings.pieces[k].vertices_m, tool.offset_m, centre_m);
        if (s.gap_m < radius_m && (!best || s.gap_m < best->gap_m)) best = s;
    };
    // In ascending order either way, so that a tie goes to the same piece.
    if (pieces < 64) maybe_near &= (std::uint64_t{1} << pieces) - 1;
    for (; maybe_near != 0; maybe_near &= maybe_near - 1)
        consider(static_cast<std::size_t>(std::countr_zero(maybe_near)));
    for (std::size_t k = 64; k < pieces; ++k) consider(k);
    return best;
}

Box tool_box(const Tool& tool) {
    Box box = bounding_box(tool.settings.pieces.front().vertices_m);
    for (const ConvexPiece& piece : tool.settings.pieces) {
        const Box b = bounding_box(piece.vertices_m);
        box.lo = {std::min(box.lo.x, b.lo.x), std::min(box.lo.y, b.lo.y)};
        box.hi = {std::max(box.hi.x, b.hi.x), std::max(box.hi.y, b.hi.y)};
    }
    box.lo += tool.offset_m;
    box.hi += tool.offset_m;
    return box;
}

}  // namespace soilbin
