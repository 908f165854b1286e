#include "engines/reference/group_pairs.hpp"

#include <cmath>

#include "bonds/pair_kinematics.hpp"
#include "engines/common/disc_loads.hpp"
#include "engines/reference/select_law.hpp"

namespace soilbin::reference {

std::size_t add_group_pairs(const bonds::LawParams& law, double dt_s, bool implicit, const Discs& d,
                            DiscNeighbours& neighbours, std::size_t g, const LaneDiscs& own, LaneSums& sums,
                            std::vector<EntryFailure>& failures) {
    const double *x = d.x_m.data(), *y = d.y_m.data(), *vx = d.vx_m_per_s.data(), *vy = d.vy_m_per_s.data();
    const double* w = d.w_rad_per_s.data();
    std::size_t touching = 0;
    for (std::size_t s = 0; s < neighbours.slots(g); ++s) {
        const std::size_t e0 = neighbours.first_entry(g) + s * kLanes;
        const std::int32_t* other = neighbours.other() + e0;
        const double* r_other = neighbours.other_r_m() + e0;
        const std::int32_t* role = neighbours.role() + e0;
        std::int32_t* intact = neighbours.intact() + e0;
        double* es = neighbours.springs_N() + e0;
        alignas(64) std::int32_t failed[kLanes];
        std::int32_t any_failed = 0;
#pragma omp simd reduction(| : any_failed) reduction(+ : touching)
        for (std::size_t l = 0; l < kLanes; ++l) {
            const std::int32_t j = other[l];
            // (Roles are compared, not tested bit by bit: GCC does not vectorise the latter here.)
            const bool valid = role[l] != DiscNeighbours::kPadding;
            const bool bonded = intact[l] != 0;
            const double xk = own.x[l], yk = own.y[l], rk = own.r[l];
            const double dx = x[j] - xk, dy = y[j] - yk;
            const double dist_sq = dx * dx + dy * dy;
            // Lane k as the pair's disc i, whichever it is: from the second
            // disc, n, t and the relative velocity turn round, so the
            // kinematics, the law and the load terms below are the same
            // numbers (the force and lever terms with the opposite sign,
            // exactly) as the first disc's, and as add_pair_load's.
            const bonds::DiscPairKinematics kin =
                bonds::disc_disc_kinematics({xk, yk}, {x[j], y[j]}, {own.vx[l], own.vy[l]}, {vx[j], vy[j]},
                                            own.w[l], w[j], rk, r_other[l], std::sqrt(dist_sq));
            const SelectedForce f = select_pair_force(law, kin.kin.delta_m, kin.kin.sum_radii_m, kin.kin.vn_m_per_s,
                                                      kin.kin.vt_m_per_s, dt_s, es[l], bonded);
            const bool adds = valid & pair_acts(bonded, dist_sq, kin.kin.sum_radii_m);
            es[l] = adds ? f.es_N : 0.0;
            const std::int32_t failed_here = valid ? f.failed : 0;
            failed[l] = failed_here;
            any_failed |= failed_here;
            intact[l] = failed_here != 0 ? 0 : intact[l];
            touching += static_cast<std::size_t>(adds & (role[l] == DiscNeighbours::kFirst) & (kin.kin.delta_m > 0.0));
            // add_pair_load's terms for disc i, in its order.
            const double nx = kin.frame.n.x, ny = kin.frame.n.y, tx = kin.frame.t.x, ty = kin.frame.t.y;
            const double fn = f.fn_N, fs = f.fs_N, cn = f.cn_Ns_per_m, cs = f.cs_Ns_per_m;
            if (adds) {
                sums.fx[l] += fs * tx - fn * nx;
                sums.fy[l] += fs * ty - fn * ny;
                sums.torque[l] += rk * fs;
            }
            if (adds & implicit) {
                sums.xx[l] += cn * nx * nx;
                sums.xy[l] += cn * nx * ny;
                sums.yy[l] += cn * ny * ny;
                sums.xx[l] += cs * tx * tx;
                sums.xy[l] += cs * tx * ty;
                sums.yy[l] += cs * ty * ty;
                sums.xw[l] += cs * tx * rk;
                sums.yw[l] += cs * ty * rk;
                sums.ww[l] += cs * rk * rk;
            }
        }
        if (!any_failed) continue;
        for (std::size_t l = 0; l < kLanes; ++l)
            if (failed[l] != 0 && role[l] == DiscNeighbours::kFirst) failures.push_back({e0 + l, failed[l]});
    }
    return touching;
}

}  // namespace soilbin::reference
