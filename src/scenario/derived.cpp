#include "scenario/derived.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace soilbin {

double lightest_mass_kg(const PackingSettings& packing) {
    if (packing.masses_kg.empty()) return 0.0;
    return *std::min_element(packing.masses_kg.begin(), packing.masses_kg.end());
}

Dashpots dashpots(const Scenario& scenario) {
    const ContactSettings& c = scenario.contact;
    const double m2 = lightest_mass_kg(scenario.packing);
    auto derive = [m2](double override_value, double k) {
        return override_value >= 0.0 ? override_value : std::sqrt(2.0 * m2 * k);  // section 2.5
    };
    return {derive(c.eta_n_Ns_per_m, c.kn_N_per_m), derive(c.eta_t_Ns_per_m, c.kt_N_per_m),
            derive(c.eta_s_Ns_per_m, c.ks_N_per_m)};
}

TimeStepBounds time_step_bounds(const Scenario& scenario) {
    const ContactSettings& c = scenario.contact;
    const double m = lightest_mass_kg(scenario.packing);
    const Dashpots eta = dashpots(scenario);
    const double z = kMaxCoordination;

    TimeStepBounds b;
    b.eq11_s = 0.465 * std::sqrt(m / c.kn_N_per_m);  // eq. 11
    // Gershgorin bound on the stiffest mode: translation sees up to 2 z k / m,
    // rotation (I = m r^2 / 2, same-spin mode) up to 4 z k_sp / m.
    const double k = std::max({c.kn_N_per_m, c.kt_N_per_m, 2.0 * c.ks_N_per_m});
    b.spring_s = 2.0 / std::sqrt(2.0 * z * k / m);
    // Explicit dashpot: the same-spin rotation mode decays at 4 z eta_s / m per
    // second; the update is stable only while dt times that stays below 2.
    b.explicit_damping_s = eta.eta_s_Ns_per_m > 0.0 ? 2.0 * m / (4.0 * z * eta.eta_s_Ns_per_m) : INFINITY;

    b.governing_s = b.eq11_s;
    b.governing_name = "eq. 11";
    if (b.spring_s < b.governing_s) {
        b.governing_s = b.spring_s;
        b.governing_name = "spring stability of the integrator";
    }
    if (c.damping == DampingScheme::explicit_paper && b.explicit_damping_s < b.governing_s) {
        b.governing_s = b.explicit_damping_s;
        b.governing_name = "explicit tangential dashpot (same-spin mode)";
    }
    return b;
}

bonds::LawParams soil_law(const Scenario& scenario) {
    const ContactSettings& c = scenario.contact;
    const Dashpots eta = dashpots(scenario);
    bonds::LawParams p;
    p.kn_N_per_m = c.kn_N_per_m;
    p.kt_N_per_m = c.kt_N_per_m;
    p.ks_N_per_m = c.ks_N_per_m;
    p.eta_n_Ns_per_m = eta.eta_n_Ns_per_m;
    p.eta_t_Ns_per_m = eta.eta_t_Ns_per_m;
    p.eta_s_Ns_per_m = eta.eta_s_Ns_per_m;
    p.tan_phi = std::tan(c.friction_deg * std::numbers::pi / 180.0);
    p.cohesion_N = c.cohesion_N;
    p.dc = c.dc;
    p.joints = c.joints;
    return p;
}

bonds::LawParams rigid_law(const Scenario& scenario, double friction_deg) {
    bonds::LawParams p = soil_law(scenario);
    p.tan_phi = std::tan(friction_deg * std::numbers::pi / 180.0);
    p.cohesion_N = 0.0;
    return p;
}

std::int64_t run_steps(const Scenario& scenario) {
    return static_cast<std::int64_t>(std::llround(scenario.run.duration_s / scenario.run.dt_s));
}

std::int64_t steps_per_sample(const Scenario& scenario) {
    return std::max<std::int64_t>(1, std::llround(scenario.run.output_every_s / scenario.run.dt_s));
}

}  // namespace soilbin
