#pragma once
// The paper's contact and bond law (section 2.4, eqs. 1-10) as pure functions
// of one pair's kinematics. Both engines and the tests call these; nothing
// here knows about bodies, lists or integration.
//
// Conventions for a pair (i, j): n is the unit vector from i to j, t = perp(n).
//   delta = r_i + r_j - r_ij             overlap (> 0 in compression), eq. 1's term
//   vn    = (v_j - v_i) . n              > 0 when the pair separates
//   vt    = (v_j - v_i) . t - (w_i r_i + w_j r_j)
//                                        slip of j's contact point past i's
// Outputs: fn > 0 pushes the pair apart (force on i is -fn n, on j +fn n);
// fs acts on i along +t and on j along -t; both discs feel the torque r fs.
// A rigid body (wall, tool) takes the place of j with w_j r_j = 0.
#include <cmath>

#include "bonds/failure_mode.hpp"
#include "bonds/normal_joints.hpp"

namespace soilbin::bonds {

// The law reads as a table, each line beside its equation: kept as laid out.
// clang-format off

struct LawParams {
    double kn_N_per_m = 0.0;      // k_np, compression (eq. 2)
    double kt_N_per_m = 0.0;      // k_t, tension (eq. 3)
    double ks_N_per_m = 0.0;      // k_sp, tangential (eq. 4)
    double eta_n_Ns_per_m = 0.0;  // dashpot beside k_np
    double eta_t_Ns_per_m = 0.0;  // dashpot beside k_t
    double eta_s_Ns_per_m = 0.0;  // dashpot beside k_sp
    double tan_phi = 0.0;         // tan of the friction angle (eqs. 5, 9, 10)
    double cohesion_N = 0.0;      // C (eqs. 5, 6)
    double dc = 0.0;              // d_c (eq. 1)
    NormalJoints joints = NormalJoints::fig5;  // what may act one way only (Fig. 5)
};

struct PairKinematics {
    double delta_m = 0.0;
    double sum_radii_m = 0.0;  // r_i + r_j (for a rigid body: r_i)
    double vn_m_per_s = 0.0;
    double vt_m_per_s = 0.0;
};

struct PairForce {
    double fn_N = 0.0;
    double fs_N = 0.0;
    // The dashpot coefficients that produced fn and fs this step, so that an
    // engine can treat them implicitly (bonds/implicit_damping.hpp).
    double cn_Ns_per_m = 0.0;
    double cs_Ns_per_m = 0.0;
    FailureMode failed = FailureMode::none;  // set on the step a bond breaks
};

// Fig. 5's joints as the bound each normal spring-dashpot may not cross: the
// no-tension joint keeps eq. 2's force at or above the floor, the
// no-compression joint keeps eq. 3's at or below the ceiling. Under
// NormalJoints::linear neither bound is ever crossed, so the force is eq. 2 or
// 3 itself, bit for bit. (A bound rather than a flag, so that the kernel's
// branch-free copy of the law is a max, a min and a select.) The joints bound
// f_n only: the Coulomb limits of eqs. 5, 9 and 10 take the spring force e_n.
inline double compression_floor_N(const LawParams& p) {
    return p.joints == NormalJoints::fig5 ? 0.0 : -INFINITY;
}
inline double tension_ceiling_N(const LawParams& p) {
    return p.joints == NormalJoints::fig5 ? 0.0 : INFINITY;
}

// The normal force of the spring force en_N and its dashpot (eq. 2 or 3)
// through its joint. A force held at the joint's bound has no dashpot in it,
// so none is reported to the implicit scheme (bonds/implicit_damping.hpp).
inline void compression_normal(const LawParams& p, const PairKinematics& k, double en_N, PairForce& f) {
    const double fn_N = en_N - p.eta_n_Ns_per_m * k.vn_m_per_s;  // eq. 2
    const double floor_N = compression_floor_N(p);
    if (fn_N < floor_N) {                                       // Fig. 5: no tension
        f.fn_N = floor_N;
        f.cn_Ns_per_m = 0.0;
    } else {
        f.fn_N = fn_N;
        f.cn_Ns_per_m = p.eta_n_Ns_per_m;
    }
}
inline void tension_normal(const LawParams& p, const PairKinematics& k, double en_N, PairForce& f) {
    const double fn_N = en_N - p.eta_t_Ns_per_m * k.vn_m_per_s;  // eq. 3
    const double ceiling_N = tension_ceiling_N(p);
    if (fn_N > ceiling_N) {                                     // Fig. 5: no compression
        f.fn_N = ceiling_N;
        f.cn_Ns_per_m = 0.0;
    } else {
        f.fn_N = fn_N;
        f.cn_Ns_per_m = p.eta_t_Ns_per_m;
    }
}

// Tangential spring increment, eq. 4: e_s += k_sp du_s with du_s = vt dt, the
// relative tangential displacement of the contact points during the step.
inline void advance_tangential_spring(const LawParams& p, const PairKinematics& k, double dt_s,
                                      double& es_N) {
    es_N += p.ks_N_per_m * k.vt_m_per_s * dt_s;
}

// A touching pair without cohesion: eq. 2 in the normal direction (through the
// no-tension joint under Fig. 5), the spring capped at Coulomb's limit
// (eq. 10) while sliding. es_N is the pair's history; it is cleared when the
// pair separates.
inline PairForce frictional_contact(const LawParams& p, const PairKinematics& k, double dt_s,
                                    double& es_N) {
    PairForce f;
    if (k.delta_m <= 0.0) {
        es_N = 0.0;
        return f;
    }
    const double en = p.kn_N_per_m * k.delta_m;                 // [e_n]_t of eq. 2
    compression_normal(p, k, en, f);                            // eq. 2
    advance_tangential_spring(p, k, dt_s, es_N);
    const double limit = en * p.tan_phi;                        // eq. 10
    if (std::fabs(es_N) > limit) {
        es_N = std::copysign(limit, es_N);                      // sliding: spring held at the limit
        f.fs_N = es_N;
    } else {
        f.fs_N = es_N + p.eta_s_Ns_per_m * k.vt_m_per_s;        // eq. 4
        f.cs_Ns_per_m = p.eta_s_Ns_per_m;
    }
    return f;
}

// An intact bond: checked for the three failures in the order of Fig. 10.
// On failure `intact` turns false, f.failed names the mode, and the returned
// force is what the paper prescribes for that step (eqs. 7-9).
inline PairForce bonded_pair(const LawParams& p, const PairKinematics& k, double dt_s, double& es_N,
                             bool& intact) {
    PairForce f;
    if (k.delta_m < -p.dc * k.sum_radii_m) {                    // eq. 1 violated
        intact = false;
        f.failed = FailureMode::tensile;
        es_N = 0.0;                                             // eqs. 7, 8
        return f;
    }
    advance_tangential_spring(p, k, dt_s, es_N);
    if (k.delta_m > 0.0) {
        const double en = p.kn_N_per_m * k.delta_m;             // eq. 2
        compression_normal(p, k, en, f);
        if (std::fabs(es_N) > en * p.tan_phi + p.cohesion_N) {  // eq. 5 violated
            intact = false;
            f.failed = FailureMode::shear_compression;
            es_N = std::copysign(en * p.tan_phi, es_N);         // eq. 9: cohesion gone, friction stays
            f.fs_N = es_N;
            return f;
        }
    } else {
        const double en = p.kt_N_per_m * k.delta_m;             // eq. 3 (en <= 0: tension)
        tension_normal(p, k, en, f);
        if (std::fabs(es_N) > p.cohesion_N) {                   // eq. 6 violated
            intact = false;
            f = PairForce{};
            f.failed = FailureMode::shear_tension;              // eqs. 7, 8
            es_N = 0.0;
            return f;
        }
    }
    f.fs_N = es_N + p.eta_s_Ns_per_m * k.vt_m_per_s;            // eq. 4
    f.cs_Ns_per_m = p.eta_s_Ns_per_m;
    return f;
}

// One entry point for a disc-disc pair: intact bonds follow bonded_pair, every
// other pair (never bonded, or broken) the frictional contact of eqs. 2 and 10.
inline PairForce pair_force(const LawParams& p, const PairKinematics& k, double dt_s, double& es_N,
                            bool& intact) {
    return intact ? bonded_pair(p, k, dt_s, es_N, intact) : frictional_contact(p, k, dt_s, es_N);
}

// clang-format on

}  // namespace soilbin::bonds
