#pragma once
// World (metres, y up, x = 0 at the bin centre) to picture pixels (y down,
// (0, 0) at the top-left corner). The bin's width fills the picture between
// two margins, so every picture of a run has the same scale and frame.
#include <cmath>

#include "geometry/vec2.hpp"

namespace soilbin::pictures {

struct PixelMap {
    double px_per_m = 1.0;
    double left_m = 0.0;  // world x at pixel column 0
    double top_m = 0.0;   // world y at pixel row 0
    int width_px = 0, height_px = 0;

    Vec2 to_px(Vec2 p_m) const { return {(p_m.x - left_m) * px_per_m, (top_m - p_m.y) * px_per_m}; }
    double length_px(double length_m) const { return length_m * px_per_m; }
};

// The bin [-bin_width/2, bin_width/2] spans bin_width_px pixels, with
// margin_px on either side; the picture shows y from top_m down to bottom_m.
inline PixelMap bin_pixel_map(double bin_width_m, int bin_width_px, int margin_px, double top_m, double bottom_m) {
    PixelMap map;
    map.px_per_m = bin_width_px / bin_width_m;
    map.left_m = -0.5 * bin_width_m - margin_px / map.px_per_m;
    map.top_m = top_m;
    map.width_px = bin_width_px + 2 * margin_px;
    map.height_px = static_cast<int>(std::ceil((top_m - bottom_m) * map.px_per_m));
    return map;
}

}  // namespace soilbin::pictures
