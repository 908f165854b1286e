#pragma once
// The one cross-check of `compare --seeds` that the chaos cannot hide: a
// disc of the bed's smallest type dropped on the floor at 0.5 m/s, without
// gravity, under the scenario's contact law and time step. Its restitution
// is decided within one contact of some 18 steps, so the engines must give
// the same number to float rounding; it is what the normal joints (Fig. 5's
// against a linear dashpot, physics.md) change: 0.229 against 0.064 at
// Table 2's step (convergence.md).
#include <string>

#include "compare/compare_engines.hpp"
#include "scenario/scenario.hpp"

namespace soilbin {

constexpr double kReboundSpeed_m_per_s = 0.5;

// The disc's speed after the bounce over its speed before, on `engine_name`
// ("box2d" through box2d_factory where one is given).
double rebound_restitution(const Scenario& scenario, const std::string& engine_name,
                           const EngineFactory& box2d_factory = {});

}  // namespace soilbin
