#include "geometry/rigid_surfaces.hpp"

#include <algorithm>

namespace soilbin {

std::array<SurfaceContact, kWallCount> wall_surfaces(const BinSettings& bin, Vec2 c) {
    const double half = 0.5 * bin.width_m;
    return {SurfaceContact{c.x + half, {-1.0, 0.0}}, SurfaceContact{half - c.x, {1.0, 0.0}},
            SurfaceContact{c.y + bin.depth_m, {0.0, -1.0}}};
}

std::optional<SurfaceContact> tool_surface(const Tool& tool, Vec2 centre_m, double radius_m) {
    std::optional<SurfaceContact> best;
    const bool boxed = tool.piece_boxes_m.size() == tool.settings.pieces.size();
    const Vec2 nominal_centre = centre_m - tool.offset_m;
    for (std::size_t k = 0; k < tool.settings.pieces.size(); ++k) {
        if (boxed && !tool.piece_boxes_m[k].near(nominal_centre, radius_m)) continue;
        const ConvexPiece& piece = tool.settings.pieces[k];
        const SurfaceContact s = closest_surface(piece.vertices_m, tool.offset_m, centre_m);
        if (s.gap_m < radius_m && (!best || s.gap_m < best->gap_m)) best = s;
    }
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
