#pragma once
// Quantities derived from a scenario's parameters: dashpot coefficients
// (section 2.5) and the time-step bounds that decide whether a run is stable
// (eq. 11 and the bounds that govern this integrator, docs/numerics.md).
#include <cstdint>

#include "bonds/contact_law.hpp"
#include "scenario/scenario.hpp"

namespace soilbin {

// The largest number of simultaneous neighbour contacts assumed for a disc
// when bounding the time step: 6, the close-packed value for equal discs.
inline constexpr int kMaxCoordination = 6;

struct Dashpots {
    double eta_n_Ns_per_m = 0.0;  // normal, compression (eq. 2)
    double eta_t_Ns_per_m = 0.0;  // normal, tension (eq. 3)
    double eta_s_Ns_per_m = 0.0;  // tangential (eq. 4)
};

struct TimeStepBounds {
    double eq11_s = 0.0;              // 0.465 sqrt(m_2 / k_np), eq. 11
    double spring_s = 0.0;            // 2 / omega_max of the undamped lattice (symplectic Euler)
    double explicit_damping_s = 0.0;  // 2 m / (4 z eta_s): same-spin mode of the explicit dashpot
    double governing_s = 0.0;         // the one the scenario's damping scheme must respect
    const char* governing_name = "";  // which of the above it is
};

// The smaller element mass m_2 of section 2.5 (the lightest element type).
double lightest_mass_kg(const PackingSettings& packing);

// eta = sqrt(2 m_2 k) for each spring unless the scenario overrides it (section 2.5).
Dashpots dashpots(const Scenario& scenario);

TimeStepBounds time_step_bounds(const Scenario& scenario);

// A run's steps (run.duration_s over dt, rounded), and the steps from one
// row of its time series to the next (run.output_every_s over dt, at least 1).
std::int64_t run_steps(const Scenario& scenario);
std::int64_t steps_per_sample(const Scenario& scenario);

// The law's parameters between two discs (Table 2), and between a disc and a
// rigid surface with its own friction angle and no cohesion.
bonds::LawParams soil_law(const Scenario& scenario);
bonds::LawParams rigid_law(const Scenario& scenario, double friction_deg);

}  // namespace soilbin
