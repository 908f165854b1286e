// Mean power: the work over the time the tool moved within the run.
#include <catch2/catch.hpp>

#include "metrics/tool_power.hpp"

using namespace soilbin;
using namespace soilbin::metrics;

TEST_CASE("the mean power divides the work by the motion time within the run", "[metrics][power]") {
    MotionSettings sine;
    sine.kind = MotionKind::sine;
    sine.start_s = 0.05;
    sine.duration_s = 0.5;
    CHECK(motion_time_in_run_s(sine, 0.3) == Approx(0.25));  // clipped by the run's end
    CHECK(*mean_power_W(10.0, sine, 0.3) == Approx(40.0));
    CHECK(*mean_power_W(10.0, sine, 1.0) == Approx(20.0));  // the whole motion window

    MotionSettings linear;
    linear.kind = MotionKind::linear;
    linear.duration_s = 0.1;
    CHECK(*mean_power_W(3.0, linear, 0.3) == Approx(30.0));

    CHECK_FALSE(mean_power_W(3.0, MotionSettings{}, 0.3).has_value());  // a fixed tool
    sine.start_s = 0.4;
    CHECK_FALSE(mean_power_W(3.0, sine, 0.3).has_value());  // starts after the run
}
