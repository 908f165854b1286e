#pragma once
// Stops a run that has blown up, before it reports a result: a NaN in the
// discs' state, or more kinetic energy than the run can have been given. The
// energy a run holds comes from the bed's height above the floor (gravity),
// the tools' work and the prescribed discs' own motion; a bed that gains a
// hundred times that (and a joule) has gone unstable (dt too large, or discs
// that started inside each other), and its numbers mean nothing.
#include <cstddef>
#include <stdexcept>
#include <string>

#include "scenario/scenario.hpp"
#include "state/world.hpp"

namespace soilbin {

class EnergyGuard {
public:
    EnergyGuard(const Scenario& scenario, const World& start);
    // Throws std::runtime_error naming the step, the disc and a hint.
    void check(const World& world, double kinetic_energy_J) const;

private:
    double gravity_m_per_s2_, floor_y_m_, dt_s_;
    double potential_J_ = 0.0;  // the bed's weight above the floor at t = 0, and the prescribed discs' energy
};

}  // namespace soilbin
