#include "lab/loading_rig.hpp"

#include <algorithm>
#include <limits>

namespace soilbin::lab {

LoadingRig::LoadingRig(const Scenario& frame, World world, std::string_view engine)
    : frame_(frame),
      engine_(make_engine(engine, frame_, std::move(world))),
      dt_s_(frame.run.dt_s),
      force_sums_N_(engine_->world().tools.size()) {}

void LoadingRig::step() {
    engine_->step();
    const World& w = engine_->world();
    for (std::size_t t = 0; t < w.tools.size(); ++t) force_sums_N_[t] += w.tools[t].force_N;
    ++steps_in_means_;
}

Vec2 LoadingRig::mean_force_N(std::size_t platen) const {
    if (steps_in_means_ == 0) return engine_->world().tools[platen].force_N;
    return (1.0 / static_cast<double>(steps_in_means_)) * force_sums_N_[platen];
}

void LoadingRig::reset_means() {
    std::fill(force_sums_N_.begin(), force_sums_N_.end(), Vec2{});
    steps_in_means_ = 0;
}

void LoadingRig::steer(std::size_t platen, Vec2 velocity_m_per_s) {
    Tool& tool = engine_->world().tools[platen];
    MotionSettings& m = tool.settings.motion;
    m.kind = MotionKind::linear;
    m.from_m = tool.offset_m;
    m.start_s = engine_->world().time_s;
    m.duration_s = std::numeric_limits<double>::infinity();
    m.velocity_m_per_s = velocity_m_per_s;
}

double servo_speed_m_per_s(double load_N, double target_N, double stiffness_N_per_m, double dt_s,
                           double max_speed_m_per_s, double gain) {
    const double speed = gain * (load_N - target_N) / (stiffness_N_per_m * dt_s);
    return std::clamp(speed, -max_speed_m_per_s, max_speed_m_per_s);
}

}  // namespace soilbin::lab
