#pragma once
// A curved bar (a shank seen in section) as convex pieces: the ring sector of
// centre-line radius R and thickness t between two angles, split into equal
// angular segments that are each replaced by the quadrilateral on their four
// corners.
#include <vector>

#include "geometry/vec2.hpp"
#include "scenario/scenario.hpp"

namespace soilbin {

// Angles in degrees, counter-clockwise from +x; the bar spans radii
// [radius - t/2, radius + t/2]. Piece k has vertices inner(θk), inner(θk+1),
// outer(θk+1), outer(θk), reordered to counter-clockwise when the sweep runs
// clockwise (end < start). A piece of angle Δ covers sin(Δ)/Δ of its sector's
// area, so keep Δ small (16 segments over 90° lose 0.16 %).
// Throws std::invalid_argument unless radius > 0, 0 < thickness < 2 radius,
// segments >= 1, 0 < |end - start| <= 360 and |end - start| / segments < 180
// (a wider piece is not convex).
std::vector<ConvexPiece> arc_pieces(Vec2 centre_m, double radius_m, double thickness_m, double start_deg,
                                    double end_deg, int segments);

}  // namespace soilbin
