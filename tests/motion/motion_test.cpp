#include <catch2/catch.hpp>

#include <cmath>

#include "motion/motion.hpp"

using namespace soilbin;

namespace {
// Section 2.2: 5 mm at 13 Hz for 1.0 s.
MotionSettings paper_vibration(double start_s) {
    MotionSettings m;
    m.kind = MotionKind::sine;
    m.amplitude_m = 0.005;
    m.frequency_Hz = 13.0;
    m.start_s = start_s;
    m.duration_s = 1.0;
    return m;
}
}  // namespace

TEST_CASE("the sine motion starts and ends at its lowest point (section 2.2)", "[motion]") {
    const MotionSettings m = paper_vibration(0.2);
    CHECK(motion_offset_m(m, 0.0).y == Approx(-0.005));
    CHECK(motion_offset_m(m, 0.2).y == Approx(-0.005));
    CHECK(motion_offset_m(m, 0.2 + 0.5 / 13.0).y == Approx(0.005));  // top of the first cycle
    CHECK(motion_offset_m(m, 1.2).y == Approx(-0.005));              // 13 whole cycles later
    CHECK(motion_offset_m(m, 2.0).y == Approx(-0.005));
    CHECK(motion_offset_m(m, 0.7).x == 0.0);
}

TEST_CASE("the step velocity is the displacement into the current pose over dt", "[motion]") {
    const MotionSettings m = paper_vibration(0.0);
    const double dt = 4e-5, t = 0.3;
    const Vec2 v = motion_velocity_m_per_s(m, t, dt);
    CHECK(v.y * dt == Approx(motion_offset_m(m, t).y - motion_offset_m(m, t - dt).y));
    // Close to the analytic 2 pi f A sin(2 pi f t) at small dt.
    CHECK(v.y == Approx(2 * M_PI * 13 * 0.005 * std::sin(2 * M_PI * 13 * (t - 0.5 * dt))).epsilon(1e-6));
    CHECK(motion_velocity_m_per_s(m, 0.0, dt).y == 0.0);  // at rest before it starts
}

TEST_CASE("linear motion moves at constant velocity inside its window only", "[motion]") {
    MotionSettings m;
    m.kind = MotionKind::linear;
    m.velocity_m_per_s = {0.15, 0.0};
    m.start_s = 0.1;
    m.duration_s = 1.0;
    CHECK(motion_offset_m(m, 0.05).x == 0.0);
    CHECK(motion_offset_m(m, 0.6).x == Approx(0.075));
    CHECK(motion_offset_m(m, 5.0).x == Approx(0.15));
}
