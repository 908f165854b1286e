#pragma once
// particles_*.csv and bonds_final.csv: the state of every disc and bond.
#include <string>

#include "state/world.hpp"

namespace soilbin {

// id, type, x_m, y_m, r_m, m_kg, vx_m_per_s, vy_m_per_s, w_rad_per_s, angle_rad
std::string particles_csv(const Discs& discs);
// bond, i, j, state (intact|broken), failure_mode, failure_time_s (empty while intact)
std::string bonds_csv(const bonds::BondTable& bonds);

}  // namespace soilbin
