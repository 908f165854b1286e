#pragma once
// One body's share of a contact's load: the one piece of arithmetic that turns
// what the law gave a contact (its unit normal n from body i to body j, the
// normal and tangential forces fn and fs, the dashpots cn and cs;
// contact_law.hpp) into a disc's load. Every engine path calls it: the plain
// engine, the Box2D bond layer and every wall and tool contact through
// engines/common/disc_loads.hpp, and the fast kernel's pair sums, scalar and
// vector (engines/reference/pair_sums.cpp).
//
// On body i the force is fs t - fn n, with t = perp(n) = (-n_y, n_x), and the
// torque r_i fs; body j gets the opposite force and the torque r_j fs (a
// tangential force turns both discs the same way). With the implicit scheme
// the disc's own dashpot terms go into its damping matrix
// (implicit_damping.hpp): cn n n^T, then cs t t^T and the lever terms, the
// lever +r_i for body i and -r_j for body j.
//
// Real is double, or a vector of several discs' values side by side with
// + - * and unary - lane by lane; Second is bool, or a mask of those lanes.
// Lane by lane the vector does the double's operations in the double's order,
// so both give the same bits.
namespace soilbin::bonds {

inline double negated_where(double v, bool where) { return where ? -v : v; }

// The force on body i, fs t - fn n.
template <class Real>
inline void force_on_first(const Real& nx, const Real& ny, const Real& fn, const Real& fs, Real& fx, Real& fy) {
    const Real tx = -ny, ty = nx;
    fx = fs * tx - fn * nx;
    fy = fs * ty - fn * ny;
}

// Adds the share of body i (second false) or j (second true) of radius r to
// s, which has fx_N, fy_N, torque_Nm and damping.{xx, xy, yy, xw, yw, ww}.
template <class Sum, class Real, class Second>
inline void add_pair_side(Sum& s, const Real& nx, const Real& ny, const Real& fn, const Real& fs, const Real& cn,
                          const Real& cs, const Real& r, const Second& second, bool implicit) {
    Real fx = nx, fy = ny;
    force_on_first(nx, ny, fn, fs, fx, fy);
    s.fx_N = s.fx_N + negated_where(fx, second);
    s.fy_N = s.fy_N + negated_where(fy, second);
    s.torque_Nm = s.torque_Nm + r * fs;
    if (!implicit) return;
    const Real tx = -ny, ty = nx;
    const Real cnx = cn * nx, cny = cn * ny, ctx = cs * tx, cty = cs * ty;
    const Real lever = negated_where(r, second);
    auto& m = s.damping;
    m.xx = m.xx + cnx * nx;  // cn n n^T
    m.xy = m.xy + cnx * ny;
    m.yy = m.yy + cny * ny;
    m.xx = m.xx + ctx * tx;  // cs t t^T
    m.xy = m.xy + ctx * ty;
    m.yy = m.yy + cty * ty;
    m.xw = m.xw + ctx * lever;  // cs t lever
    m.yw = m.yw + cty * lever;
    m.ww = m.ww + cs * lever * lever;
}

}  // namespace soilbin::bonds
