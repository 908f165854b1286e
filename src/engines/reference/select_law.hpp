#pragma once
// The law of bonds/contact_law.hpp (eqs. 1-10) written without branches, so
// that a loop can run it on several pairs at once. Every case of the branchy
// law is computed and the one that applies is selected, so each output is the
// very number the branchy law gives (tests/engines/reference/select_law_test.cpp
// holds the two equal, bit for bit, over every case).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "bonds/contact_law.hpp"

namespace soilbin::reference {

struct SelectedForce {
    double fn_N, fs_N;                // as bonds::PairForce
    double cn_Ns_per_m, cs_Ns_per_m;  // the dashpots that acted
    double es_N;                      // the tangential spring after the step
    std::int64_t failed;  // a bonds::FailureMode (as wide as a double, so that loops of doubles keep eight lanes)
};

// bonds::pair_force for a pair with kinematics (delta_m, sum_radii_m,
// vn_m_per_s, vt_m_per_s), spring es_N before the step, bonded or not.
inline SelectedForce select_pair_force(const bonds::LawParams& p, double delta_m, double sum_radii_m, double vn_m_per_s,
                                       double vt_m_per_s, double dt_s, double es_N, bool intact) {
    const double es_advanced = es_N + p.ks_N_per_m * vt_m_per_s * dt_s;  // eq. 4
    const bool compressed = delta_m > 0.0;
    const double en_compression = p.kn_N_per_m * delta_m;  // eq. 2
    // Through Fig. 5's joints (bonds::compression_normal, bonds::tension_normal):
    // std::max(x, floor_N) is (x < floor_N ? floor_N : x), the branchy law's test;
    // std::min(x, ceiling_N) is (ceiling_N < x ? ceiling_N : x).
    const double floor_N = bonds::compression_floor_N(p), ceiling_N = bonds::tension_ceiling_N(p);
    const double fn_compression_free = en_compression - p.eta_n_Ns_per_m * vn_m_per_s;
    const double fn_compression = std::max(fn_compression_free, floor_N);
    const double cn_compression = fn_compression_free < floor_N ? 0.0 : p.eta_n_Ns_per_m;
    const double fn_tension_free = p.kt_N_per_m * delta_m - p.eta_t_Ns_per_m * vn_m_per_s;  // eq. 3
    const double fn_tension = std::min(fn_tension_free, ceiling_N);
    const double cn_tension = fn_tension_free > ceiling_N ? 0.0 : p.eta_t_Ns_per_m;
    const double fs_elastic = es_advanced + p.eta_s_Ns_per_m * vt_m_per_s;  // eq. 4
    const double friction = en_compression * p.tan_phi;                     // eqs. 9, 10
    const double es_at_friction = std::copysign(friction, es_advanced);
    const double abs_es = std::fabs(es_advanced);

    // An intact bond: the failures in the order of Fig. 10.
    const bool tensile = delta_m < -p.dc * sum_radii_m;                                         // eq. 1
    const bool shear_compression = !tensile & compressed & (abs_es > friction + p.cohesion_N);  // eq. 5
    const bool shear_tension = !tensile & !compressed & (abs_es > p.cohesion_N);                // eq. 6
    const bool bond_force_gone = tensile | shear_tension;                                       // eqs. 7, 8
    // Not bonded: Coulomb's limit while touching.
    const bool sliding = abs_es > friction;  // eq. 10

    // Each output: the bonded case, else the unbonded one.
    SelectedForce f;
    f.failed = intact ? static_cast<std::int64_t>(tensile) * static_cast<std::int64_t>(bonds::FailureMode::tensile) +
                            static_cast<std::int64_t>(shear_compression) *
                                static_cast<std::int64_t>(bonds::FailureMode::shear_compression) +
                            static_cast<std::int64_t>(shear_tension) *
                                static_cast<std::int64_t>(bonds::FailureMode::shear_tension)
                      : 0;
    const double fn_bonded = compressed ? fn_compression : fn_tension;
    const double cn_bonded = compressed ? cn_compression : cn_tension;
    const double es_bonded = shear_compression ? es_at_friction : es_advanced;  // eq. 9
    const double fs_bonded = shear_compression ? es_at_friction : fs_elastic;
    const double cs_bonded = shear_compression ? 0.0 : p.eta_s_Ns_per_m;
    const double es_unbonded = sliding ? es_at_friction : es_advanced;
    const double fs_unbonded = sliding ? es_at_friction : fs_elastic;
    const double cs_unbonded = sliding ? 0.0 : p.eta_s_Ns_per_m;
    const bool bond_acts = intact & !bond_force_gone;
    const bool contact_acts = !intact & compressed;
    f.fn_N = bond_acts ? fn_bonded : contact_acts ? fn_compression : 0.0;
    f.cn_Ns_per_m = bond_acts ? cn_bonded : contact_acts ? cn_compression : 0.0;
    f.es_N = bond_acts ? es_bonded : contact_acts ? es_unbonded : 0.0;
    f.fs_N = bond_acts ? fs_bonded : contact_acts ? fs_unbonded : 0.0;
    f.cs_Ns_per_m = bond_acts ? cs_bonded : contact_acts ? cs_unbonded : 0.0;
    return f;
}

}  // namespace soilbin::reference
