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
    double length_per_m = 1000.0;     // Box2D units per metre
    double force_per_N = 1000.0;      // kg unit / s^2 per N: length_per_m
    double torque_per_Nm = 1.0e6;     // kg unit^2 / s^2 per N m: length_per_m^2
    double inertia_per_kgm2 = 1.0e6;  // kg unit^2 per kg m^2: length_per_m^2
    double origin_y_m = 0.0;          // y of the Box2D origin in soilbin coordinates (the bin's mid-depth)

    static UnitScale for_length(double units_per_m, double origin_y_m) {
        return {units_per_m, units_per_m, units_per_m * units_per_m, units_per_m * units_per_m, origin_y_m};
    }

    b2Vec2 position(Vec2 p_m) const {
        return {static_cast<float>(p_m.x * length_per_m), static_cast<float>((p_m.y - origin_y_m) * length_per_m)};
    }
    Vec2 position_m(b2Vec2 p) const { return {p.x / length_per_m, p.y / length_per_m + origin_y_m}; }
    // Displacements and velocities scale like lengths but are not shifted.
    b2Vec2 offset(Vec2 d_m) const {
        return {static_cast<float>(d_m.x * length_per_m), static_cast<float>(d_m.y * length_per_m)};
    }
    Vec2 offset_m(b2Vec2 d) const { return {d.x / length_per_m, d.y / length_per_m}; }
    float length(double m) const { return static_cast<float>(m * length_per_m); }
    b2Vec2 force(Vec2 f_N) const {
        return {static_cast<float>(f_N.x * force_per_N), static_cast<float>(f_N.y * force_per_N)};
    }
    float torque(double t_Nm) const { return static_cast<float>(t_Nm * torque_per_Nm); }
    float inertia(double i_kgm2) const { return static_cast<float>(i_kgm2 * inertia_per_kgm2); }
};

}  // namespace soilbin::box2d
