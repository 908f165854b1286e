#pragma once
// The per-disc implicit dashpot (docs/numerics.md).
//
// With Table 2's values the explicit update v += dt F / m is unstable for the
// mode in which neighbouring discs spin the same way: that mode decays at
// about 4 z eta_s / m, and dt times that exceeds 2 for a 7 mm disc with five
// or more contacts. Here each disc treats the dashpot terms in its *own*
// velocity implicitly and its neighbours' explicitly:
//
//   (M + dt D) du = dt F,      u = (vx, vy, w),  M = diag(m, m, I)
//
// where F is the usual total force (springs, dashpots, gravity) at the start
// of the step and D = sum over the disc's contacts of
//   c_n n n^T  (normal dashpot; n padded with a zero lever)
//   c_s g g^T  with g = (t, +-r): the tangential dashpot through the contact point.
// For D = 0 this is the paper's explicit update. The damping part of the map
// has spectral radius <= 1 at any dt (D - A and D + A are both positive
// semi-definite for a sum of rank-one dashpot terms), so eq. 11 and the spring
// bound are the only limits left (src/scenario/derived.cpp).
#include "geometry/vec2.hpp"

namespace soilbin::bonds {

// Symmetric 3x3 over (vx, vy, w), units N s/m, N s and N m s; each contact's
// terms are added by add_pair_side (pair_side_load.hpp).
struct DampingMatrix {
    double xx = 0, xy = 0, yy = 0, xw = 0, yw = 0, ww = 0;
};

struct VelocityIncrement {
    double dvx_m_per_s = 0, dvy_m_per_s = 0, dw_rad_per_s = 0;
};

// Solves (M + dt D) du = dt F by Cramer's rule (the matrix is symmetric
// positive definite, so the determinant never vanishes).
inline VelocityIncrement implicit_increment(double m_kg, double inertia_kgm2, const DampingMatrix& d, double fx_N,
                                            double fy_N, double torque_Nm, double dt_s) {
    const double a = m_kg + dt_s * d.xx, b = dt_s * d.xy, c = dt_s * d.xw;
    const double e = m_kg + dt_s * d.yy, f = dt_s * d.yw;
    const double i = inertia_kgm2 + dt_s * d.ww;
    const double r0 = dt_s * fx_N, r1 = dt_s * fy_N, r2 = dt_s * torque_Nm;
    // Cofactors of [[a b c] [b e f] [c f i]].
    const double c00 = e * i - f * f, c01 = c * f - b * i, c02 = b * f - c * e;
    const double c11 = a * i - c * c, c12 = b * c - a * f, c22 = a * e - b * b;
    const double inv_det = 1.0 / (a * c00 + b * c01 + c * c02);
    return {inv_det * (c00 * r0 + c01 * r1 + c02 * r2), inv_det * (c01 * r0 + c11 * r1 + c12 * r2),
            inv_det * (c02 * r0 + c12 * r1 + c22 * r2)};
}

}  // namespace soilbin::bonds
