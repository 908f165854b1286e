#pragma once
// The one place where SI quantities become Box2D's units and back.
//
// Box2D 2.4.1 (Debian's build) is tuned for bodies of 0.1-10 length units:
// fat-AABB margin 0.1, linear slop 0.005, at most 2 units of travel per step.
// Millimetre discs in metres would make the broadphase pair nearly every disc
// with every other, so the world runs in scaled units (default: 1 unit =
// 1 mm). Mass stays in kg and time in s, so a force is kg unit / s^2 and a
// torque kg unit^2 / s^2. The origin sits at the bin's centre, where float
// positions are finest.
#include <box2d/box2d.h>

#include "geometry/vec2.hpp"

namespace soilbin::box2d {

struct UnitScale {
    double units_per_m = 1000.0;
    double origin_y_m = 0.0;  // y of the Box2D origin in soilbin coordinates (the bin's mid-depth)

    b2Vec2 position(Vec2 p_m) const {
        return {static_cast<float>(p_m.x * units_per_m), static_cast<float>((p_m.y - origin_y_m) * units_per_m)};
    }
    Vec2 position_m(b2Vec2 p) const { return {p.x / units_per_m, p.y / units_per_m + origin_y_m}; }
    b2Vec2 velocity(Vec2 v_m_per_s) const {
        return {static_cast<float>(v_m_per_s.x * units_per_m), static_cast<float>(v_m_per_s.y * units_per_m)};
    }
    Vec2 velocity_m_per_s(b2Vec2 v) const { return {v.x / units_per_m, v.y / units_per_m}; }
    float length(double m) const { return static_cast<float>(m * units_per_m); }
    b2Vec2 force(Vec2 f_N) const { return velocity(f_N); }  // kg m/s^2 -> kg unit/s^2
    float torque(double t_Nm) const { return static_cast<float>(t_Nm * units_per_m * units_per_m); }
    float inertia(double i_kgm2) const { return static_cast<float>(i_kgm2 * units_per_m * units_per_m); }
};

}  // namespace soilbin::box2d
