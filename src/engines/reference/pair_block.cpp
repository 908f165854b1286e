#include "engines/reference/pair_block.hpp"

#include <algorithm>
#include <cmath>

#include "bonds/pair_kinematics.hpp"
#include "engines/common/disc_loads.hpp"
#include "engines/reference/select_law.hpp"
#include "engines/reference/transpose8.hpp"

namespace soilbin::reference {

void PairBlock::reserve(std::size_t n) {
    if (nx.size() >= n) return;
    for (auto* v : {&nx, &ny, &delta_m, &fn_N, &fs_N, &cn_Ns_per_m, &cs_Ns_per_m}) v->resize(n);
    for (auto* v : {&failed, &acts}) v->resize(n);
}

namespace {
// Discs disc[0..7]'s fields into rows[f][lane0 .. lane0 + 7], f a DiscField.
[[gnu::always_inline]] inline void load_disc_rows(const DiscRecords& records, const std::int32_t disc[8],
                                                  double (&rows)[kDiscFields][PairBlock::kTile], std::size_t lane0) {
#if defined(__AVX512F__)
    __m512d in[8], out[8];
    for (int l = 0; l < 8; ++l) in[l] = _mm512_load_pd(records[static_cast<std::size_t>(disc[l])].field);
    transpose8(in, out);
    for (int f = 0; f < kDiscFields; ++f) _mm512_storeu_pd(rows[f] + lane0, out[f]);
#else
    for (int l = 0; l < 8; ++l)
        for (int f = 0; f < kDiscFields; ++f)
            rows[f][lane0 + l] = records[static_cast<std::size_t>(disc[l])].field[f];
#endif
}

// Pairs [first_pair, first_pair + m) of the list (m <= PairBlock::kTile), with
// their discs' fields in the block's rows, into entries [at, at + m).
void evaluate_tile(const bonds::LawParams& law, double dt_s, const std::int32_t* intact, NeighbourList& list,
                   std::size_t first_pair, std::size_t m, std::size_t end_disc, PairBlock& block, std::size_t at) {
    const double *xi = block.rows_i[kX], *yi = block.rows_i[kY], *vxi = block.rows_i[kVx];
    const double *vyi = block.rows_i[kVy], *wi = block.rows_i[kW], *ri = block.rows_i[kR];
    const double *xj = block.rows_j[kX], *yj = block.rows_j[kY], *vxj = block.rows_j[kVx];
    const double *vyj = block.rows_j[kVy], *wj = block.rows_j[kW], *rj = block.rows_j[kR];
    const std::int32_t* second = list.second_discs() + first_pair;
    double* es = list.springs_N().data() + first_pair;
    intact += first_pair;
    double *nx = block.nx.data() + at, *ny = block.ny.data() + at, *delta = block.delta_m.data() + at;
    double *fn = block.fn_N.data() + at, *fs = block.fs_N.data() + at;
    double *cn = block.cn_Ns_per_m.data() + at, *cs = block.cs_Ns_per_m.data() + at;
    std::int32_t *failed = block.failed.data() + at, *acts = block.acts.data() + at;
#pragma omp simd
    for (std::size_t q = 0; q < m; ++q) {
        const bool reaches_past_end = static_cast<std::size_t>(second[q]) >= end_disc;
        const double dx = xj[q] - xi[q], dy = yj[q] - yi[q];
        const double dist_sq = dx * dx + dy * dy;
        const bonds::DiscPairKinematics k =
            bonds::disc_disc_kinematics({xi[q], yi[q]}, {xj[q], yj[q]}, {vxi[q], vyi[q]}, {vxj[q], vyj[q]}, wi[q],
                                        wj[q], ri[q], rj[q], std::sqrt(dist_sq));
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
}  // namespace

void evaluate_pair_block(const bonds::LawParams& law, double dt_s, const DiscRecords& records,
                         const std::int32_t* intact, NeighbourList& list, std::size_t first_pair,
                         std::size_t end_pair, std::size_t end_disc, PairBlock& block) {
    const std::size_t n = end_pair - first_pair;
    block.reserve(n);
    for (std::size_t tile0 = 0; tile0 < n; tile0 += PairBlock::kTile) {
        const std::size_t m = std::min(PairBlock::kTile, n - tile0);
        const std::int32_t* first = list.first_discs() + first_pair + tile0;
        const std::int32_t* second = list.second_discs() + first_pair + tile0;
        // The tile's discs, eight pairs at a time (the last eight padded with the tile's first pair).
        for (std::size_t q0 = 0; q0 < m; q0 += 8) {
            std::int32_t i8[8], j8[8];
            for (std::size_t l = 0; l < 8; ++l) {
                const std::size_t q = q0 + l < m ? q0 + l : 0;
                i8[l] = first[q];
                // A pair reaching past the end reads its first disc twice, and is not used.
                j8[l] = static_cast<std::size_t>(second[q]) >= end_disc ? first[q] : second[q];
            }
            load_disc_rows(records, i8, block.rows_i, q0);
            load_disc_rows(records, j8, block.rows_j, q0);
        }
        evaluate_tile(law, dt_s, intact, list, first_pair + tile0, m, end_disc, block, tile0);
    }
}

}  // namespace soilbin::reference
