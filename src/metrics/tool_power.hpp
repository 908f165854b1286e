#pragma once
// Work and mean power of a tool (docs/metrics.md).
#include <optional>

#include "scenario/scenario.hpp"

namespace soilbin::metrics {

// How long the tool moved within [0, run_s]: its motion window [t0, t0 + T]
// clipped to the run; zero for a fixed tool.
double motion_time_in_run_s(const MotionSettings& motion, double run_s);

// work_J over motion_time_in_run_s; empty when the tool did not move.
std::optional<double> mean_power_W(double work_J, const MotionSettings& motion, double run_s);

}  // namespace soilbin::metrics
