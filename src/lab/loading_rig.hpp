#pragma once
// Steps a lab test: the engine holding the specimen and the platens, the
// platens steered as a test machine drives them, and each platen's load
// averaged over a sample interval, as a load cell reads it (one step's
// contact forces ring with the discs' vibration).
#include <memory>
#include <string_view>
#include <vector>

#include "engines/engine.hpp"

namespace soilbin::lab {

class LoadingRig {
public:
    // Keeps its own copy of the frame: an engine holds on to its scenario.
    LoadingRig(const Scenario& frame, World world, std::string_view engine);

    // One time step; adds each platen's force (the soil's on it) to its mean.
    void step();
    // Each platen's mean force since the last reset_means(), N.
    Vec2 mean_force_N(std::size_t platen) const;
    void reset_means();

    // The platen keeps this velocity from now on, from where it stands.
    void steer(std::size_t platen, Vec2 velocity_m_per_s);
    Vec2 offset_m(std::size_t platen) const { return engine_->world().tools[platen].offset_m; }

    const World& world() const { return engine_->world(); }
    World& world() { return engine_->world(); }
    double dt_s() const { return dt_s_; }

private:
    Scenario frame_;  // before engine_, which refers to it
    std::unique_ptr<Engine> engine_;
    double dt_s_;
    std::vector<Vec2> force_sums_N_;
    std::size_t steps_in_means_ = 0;
};

// The speed that brings a servo-controlled platen's load to its target: the
// load's error over the stiffness of the discs against the platen, a share
// `gain` of it per step (gain < 1 keeps the loop from overshooting), at
// most `max_speed`. Positive where the load is above the target: the platen
// then backs off.
double servo_speed_m_per_s(double load_N, double target_N, double stiffness_N_per_m, double dt_s,
                           double max_speed_m_per_s, double gain = 0.1);

}  // namespace soilbin::lab
