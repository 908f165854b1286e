#pragma once
// From two bodies' positions and velocities to the scalar kinematics the law
// needs (bonds/contact_law.hpp); the way back, from the law's scalar forces to
// the bodies' loads, is pair_side_load.hpp. Shared by every engine so that
// they agree on every sign.
#include <cmath>

#include "bonds/contact_law.hpp"
#include "geometry/vec2.hpp"

namespace soilbin::bonds {

struct ContactFrame {
    Vec2 n{};  // unit normal from body i towards body j
    Vec2 t{};  // perp(n)
};

// A disc pair's frame and kinematics.
struct DiscPairKinematics {
    ContactFrame frame;
    PairKinematics kin;
};

// A disc pair's kinematics from what they are made of: the separation
// x_j - x_i, the relative velocity v_j - v_i, the spin term w_i r_i + w_j r_j,
// r_i + r_j, the distance |x_j - x_i| (> 0) and its inverse. (Returned by
// value, with no reference out, so that loops over many pairs can run several
// at once; the reference kernel finds the parts beforehand, beside other work.)
inline DiscPairKinematics disc_disc_kinematics_from(Vec2 separation_m, Vec2 dv_m_per_s, double spin_m_per_s,
                                                    double sum_radii_m, double distance_m,
                                                    double inverse_distance_per_m) {
    DiscPairKinematics out;
    ContactFrame& frame = out.frame;
    frame.n = inverse_distance_per_m * separation_m;
    frame.t = perp(frame.n);
    PairKinematics& k = out.kin;
    k.sum_radii_m = sum_radii_m;
    k.delta_m = sum_radii_m - distance_m;  // eq. 1's overlap term
    k.vn_m_per_s = dot(dv_m_per_s, frame.n);
    k.vt_m_per_s = dot(dv_m_per_s, frame.t) - spin_m_per_s;
    return out;
}

// Disc i and disc j. `distance_m` is |x_j - x_i| (> 0), computed by the caller
// that already has it from the neighbour test.
inline DiscPairKinematics disc_disc_kinematics(Vec2 xi, Vec2 xj, Vec2 vi, Vec2 vj, double wi, double wj, double ri,
                                               double rj, double distance_m) {
    return disc_disc_kinematics_from(xj - xi, vj - vi, wi * ri + wj * rj, ri + rj, distance_m, 1.0 / distance_m);
}

// Disc i against a rigid surface (wall or tool) that translates at v_body.
// n points from the disc centre to the closest surface point, at `gap_m` from
// the centre (the overlap is r_i - gap).
inline PairKinematics disc_rigid_kinematics(Vec2 n, Vec2 vi, double wi, double ri, double gap_m, Vec2 v_body,
                                            ContactFrame& frame) {
    frame.n = n;
    frame.t = perp(n);
    const Vec2 dv = v_body - vi;
    PairKinematics k;
    k.sum_radii_m = ri;
    k.delta_m = ri - gap_m;
    k.vn_m_per_s = dot(dv, n);
    k.vt_m_per_s = dot(dv, frame.t) - wi * ri;
    return k;
}

}  // namespace soilbin::bonds
