#include "motion/motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace soilbin {

Vec2 motion_offset_m(const MotionSettings& m, double t) {
    switch (m.kind) {
        case MotionKind::fixed: return {};
        case MotionKind::sine: {
            if (t < m.start_s || t > m.start_s + m.duration_s) return {0.0, -m.amplitude_m};
            const double phase = 2.0 * std::numbers::pi * m.frequency_Hz * (t - m.start_s);
            return {0.0, -m.amplitude_m * std::cos(phase)};
        }
        case MotionKind::linear: {
            const double elapsed = std::clamp(t - m.start_s, 0.0, m.duration_s);
            return m.from_m + elapsed * m.velocity_m_per_s;
        }
    }
    return {};
}

Vec2 motion_velocity_m_per_s(const MotionSettings& m, double t, double dt) {
    return (1.0 / dt) * (motion_offset_m(m, t) - motion_offset_m(m, t - dt));
}

}  // namespace soilbin
