#include "engines/reference/pair_block.hpp"

#include <cmath>

#include "bonds/pair_kinematics.hpp"
#include "engines/common/disc_loads.hpp"
#include "engines/reference/select_law.hpp"

namespace soilbin::reference {

void PairBlock::reserve(std::size_t n) {
    if (nx.size() >= n) return;
    for (auto* v : {&nx, &ny, &delta_m, &fn_N, &fs_N, &cn_Ns_per_m, &cs_Ns_per_m}) v->resize(n);
    for (auto* v : {&failed, &acts}) v->resize(n);
}

void evaluate_pair_block(const bonds::LawParams& law, double dt_s, const Discs& d, const std::int32_t* intact,
                         NeighbourList& list, std::size_t first_pair, std::size_t end_pair, std::size_t end_disc,
                         PairBlock& block) {
    const std::size_t n = end_pair - first_pair;
    block.reserve(n);
    const double *x = d.x_m.data(), *y = d.y_m.data(), *vx = d.vx_m_per_s.data(), *vy = d.vy_m_per_s.data();
    const double *w = d.w_rad_per_s.data(), *r = d.r_m.data();
    const std::int32_t* first = list.first_discs() + first_pair;
    const std::int32_t* second = list.second_discs() + first_pair;
    double* es = list.springs_N().data() + first_pair;
    intact += first_pair;
    double *nx = block.nx.data(), *ny = block.ny.data(), *delta = block.delta_m.data();
    double *fn = block.fn_N.data(), *fs = block.fs_N.data();
    double *cn = block.cn_Ns_per_m.data(), *cs = block.cs_Ns_per_m.data();
    std::int32_t *failed = block.failed.data(), *acts = block.acts.data();
#pragma omp simd
    for (std::size_t q = 0; q < n; ++q) {
        const std::int32_t i = first[q];
        const bool reaches_past_end = static_cast<std::size_t>(second[q]) >= end_disc;
        const std::int32_t j = reaches_past_end ? i : second[q];
        const double dx = x[j] - x[i], dy = y[j] - y[i];
        const double dist_sq = dx * dx + dy * dy;
        const bonds::DiscPairKinematics k = bonds::disc_disc_kinematics(
            {x[i], y[i]}, {x[j], y[j]}, {vx[i], vy[i]}, {vx[j], vy[j]}, w[i], w[j], r[i], r[j], std::sqrt(dist_sq));
        const bool bonded = intact[q] != 0;
        const SelectedForce f = select_pair_force(law, k.kin.delta_m, k.kin.sum_radii_m, k.kin.vn_m_per_s,
                                                  k.kin.vt_m_per_s, dt_s, es[q], bonded);
        const bool adds = pair_acts(bonded, dist_sq, k.kin.sum_radii_m);
        nx[q] = k.frame.n.x;
        ny[q] = k.frame.n.y;
        delta[q] = k.kin.delta_m;
        fn[q] = f.fn_N;
        fs[q] = f.fs_N;
        cn[q] = f.cn_Ns_per_m;
        cs[q] = f.cs_Ns_per_m;
        es[q] = reaches_past_end ? es[q] : adds ? f.es_N : 0.0;
        failed[q] = f.failed;
        acts[q] = adds;
    }
}

}  // namespace soilbin::reference
