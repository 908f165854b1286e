#pragma once
#include "geometry/vec2.hpp"

namespace soilbin {

// An axis-aligned bounding box, m.
struct Box {
    Vec2 lo{}, hi{};

    // True if p lies within `margin_m` of the box.
    bool near(Vec2 p, double margin_m) const {
        return p.x > lo.x - margin_m && p.x < hi.x + margin_m && p.y > lo.y - margin_m && p.y < hi.y + margin_m;
    }
};

}  // namespace soilbin
