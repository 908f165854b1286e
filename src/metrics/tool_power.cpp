#include "metrics/tool_power.hpp"

#include <algorithm>

namespace soilbin::metrics {

double motion_time_in_run_s(const MotionSettings& motion, double run_s) {
    if (motion.kind == MotionKind::fixed) return 0.0;
    const double begin = std::max(0.0, motion.start_s);
    const double end = std::min(run_s, motion.start_s + motion.duration_s);
    return std::max(0.0, end - begin);
}

std::optional<double> mean_power_W(double work_J, const MotionSettings& motion, double run_s) {
    const double t = motion_time_in_run_s(motion, run_s);
    if (t <= 0.0) return std::nullopt;
    return work_J / t;
}

}  // namespace soilbin::metrics
