#pragma once
// Prescribed tool paths (section 2.2). A tool only translates; its offset is
// measured from the nominal position given in the scenario.
#include "geometry/vec2.hpp"
#include "scenario/scenario.hpp"

namespace soilbin {

// static: zero. sine: vertical -A cos(2 pi f (t - t0)) during [t0, t0 + T] and
// -A outside it, so the tool starts and ends at its lowest point. linear:
// from + v (t - t0), t clamped to [t0, t0 + T].
Vec2 motion_offset_m(const MotionSettings& motion, double t_s);

// The velocity both engines give a tool on the step that starts at t: the
// backward difference over the previous step, (offset(t) - offset(t - dt)) / dt,
// i.e. exactly how far the tool moved into the current pose. Box2D moves a
// kinematic body by v dt, so the two engines see the same displacements.
Vec2 motion_velocity_m_per_s(const MotionSettings& motion, double t_s, double dt_s);

}  // namespace soilbin
