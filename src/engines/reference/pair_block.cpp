#include "engines/reference/pair_block.hpp"

#include <algorithm>
#include <cmath>

#include "bonds/pair_kinematics.hpp"
#include "engines/common/disc_loads.hpp"
#include "engines/reference/record_rows.hpp"
#include "engines/reference/select_law.hpp"

namespace soilbin::reference {

void PairBlock::start(std::size_t n) {
    if (failed.size() < n) failed.resize(n);
    touching_pairs = 0;
    any_failed = false;
}

namespace {
using TileRows = double[kPairRows][PairBlock::kTile];

// The rows of pairs [q0, q0 + n) (n <= 8) from their discs' fields, di[f][l]
// and dj[f][l] for pair q0 + l.
[[gnu::always_inline]] inline void pair_rows(const double (&di)[kDiscFields][8], const double (&dj)[kDiscFields][8],
                                             std::size_t n, TileRows& rows, std::size_t q0) {
#pragma omp simd
    for (std::size_t l = 0; l < n; ++l) {
        const double dx = dj[kX][l] - di[kX][l], dy = dj[kY][l] - di[kY][l];
        const double dist_sq = dx * dx + dy * dy;
        const double dist = std::sqrt(dist_sq);
        rows[kSepX][q0 + l] = dx, rows[kSepY][q0 + l] = dy;
        rows[kDvx][q0 + l] = dj[kVx][l] - di[kVx][l], rows[kDvy][q0 + l] = dj[kVy][l] - di[kVy][l];
        rows[kSpin][q0 + l] = di[kW][l] * di[kR][l] + dj[kW][l] * dj[kR][l];
        rows[kSumR][q0 + l] = di[kR][l] + dj[kR][l];
        rows[kDistSq][q0 + l] = dist_sq, rows[kDist][q0 + l] = dist, rows[kInverseDist][q0 + l] = 1.0 / dist;
    }
}

// The rows of pairs [q0, q0 + 8), of discs i8[l] and j8[l], from their records.
[[gnu::always_inline]] inline void load_pair_rows(const DiscRecords& records, const std::int32_t i8[8],
                                                  const std::int32_t j8[8], TileRows& rows, std::size_t q0) {
#if SOILBIN_GATHER6
    const double *rec_i[8], *rec_j[8];
    for (int l = 0; l < 8; ++l) {
        rec_i[l] = records[static_cast<std::size_t>(i8[l])].field;
        rec_j[l] = records[static_cast<std::size_t>(j8[l])].field;
    }
    __m512d di[kDiscFields], dj[kDiscFields];
    gather6(rec_i, di);
    gather6(rec_j, dj);
    // pair_rows, eight lanes at once: the same operations in the same order.
    const __m512d dx = _mm512_sub_pd(dj[kX], di[kX]), dy = _mm512_sub_pd(dj[kY], di[kY]);
    const __m512d dist_sq = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
    const __m512d dist = _mm512_sqrt_pd(dist_sq);
    _mm512_store_pd(rows[kSepX] + q0, dx);
    _mm512_store_pd(rows[kSepY] + q0, dy);
    _mm512_store_pd(rows[kDvx] + q0, _mm512_sub_pd(dj[kVx], di[kVx]));
    _mm512_store_pd(rows[kDvy] + q0, _mm512_sub_pd(dj[kVy], di[kVy]));
    _mm512_store_pd(rows[kSpin] + q0, _mm512_add_pd(_mm512_mul_pd(di[kW], di[kR]), _mm512_mul_pd(dj[kW], dj[kR])));
    _mm512_store_pd(rows[kSumR] + q0, _mm512_add_pd(di[kR], dj[kR]));
    _mm512_store_pd(rows[kDistSq] + q0, dist_sq);
    _mm512_store_pd(rows[kDist] + q0, dist);
    _mm512_store_pd(rows[kInverseDist] + q0, _mm512_div_pd(_mm512_set1_pd(1.0), dist));
#else
    double di[kDiscFields][8], dj[kDiscFields][8];
    for (int l = 0; l < 8; ++l)
        for (int f = 0; f < kDiscFields; ++f) {
            di[f][l] = records[static_cast<std::size_t>(i8[l])].field[f];
            dj[f][l] = records[static_cast<std::size_t>(j8[l])].field[f];
        }
    pair_rows(di, dj, 8, rows, q0);
#endif
}

// The rows of a tile's m pairs (discs first[q] and second[q]), eight pairs at
// a time, the last eight padded with the tile's first pair. Where
// ReachesPast, a pair reaching disc end_disc or beyond reads its first disc
// twice, and is not used.
template <bool ReachesPast>
void lay_out_tile(const DiscRecords& records, const std::int32_t* first, const std::int32_t* second, std::size_t m,
                  std::size_t end_disc, PairBlock& block) {
    if constexpr (ReachesPast)
        for (std::size_t q = 0; q < m; ++q) block.reaches_past_end[q] = static_cast<std::size_t>(second[q]) >= end_disc;
    for (std::size_t q0 = 0; q0 < m; q0 += 8) {
        const std::int32_t *i8 = first + q0, *j8 = second + q0;
        std::int32_t padded_i[8], padded_j[8];
        if (ReachesPast || q0 + 8 > m) {
            for (std::size_t l = 0; l < 8; ++l) {
                const std::size_t q = q0 + l < m ? q0 + l : 0;
                padded_i[l] = first[q];
                padded_j[l] = ReachesPast && block.reaches_past_end[q] ? first[q] : second[q];
            }
            i8 = padded_i, j8 = padded_j;
        }
        load_pair_rows(records, i8, j8, block.rows, q0);
    }
}

// Pairs [first_pair, first_pair + m) of the list (m <= PairBlock::kTile), with
// their rows in the block's, into the block's forces (then the ring's
// records) and its entries from `at` on.
template <bool ReachesPast>
[[gnu::always_inline]] inline void evaluate_tile(const bonds::LawParams& law_params, double dt_s, double* es,
                                                 std::size_t first_pair, std::size_t m, const PairForces* kept,
                                                 PairBlock& block, std::size_t at) {
    const double *sep_x = block.rows[kSepX], *sep_y = block.rows[kSepY], *dvx = block.rows[kDvx];
    const double *dvy = block.rows[kDvy], *spin = block.rows[kSpin], *sum_r = block.rows[kSumR];
    const double *dist_sq = block.rows[kDistSq], *dist = block.rows[kDist], *inverse_dist = block.rows[kInverseDist];
    const std::int64_t *intact = block.bonded, *reaches = block.reaches_past_end;
    double *nx = block.forces[kNx], *ny = block.forces[kNy], *fn = block.forces[kFn], *fs = block.forces[kFs];
    double *cn = block.forces[kCn], *cs = block.forces[kCs];
    // Only read where ReachesPast: the forces of the pairs evaluated by the thread of their second disc.
    const double *knx = nullptr, *kny = nullptr, *kfn = nullptr, *kfs = nullptr, *kcn = nullptr, *kcs = nullptr;
    if constexpr (ReachesPast) {
        knx = kept->nx.data() + first_pair, kny = kept->ny.data() + first_pair;
        kfn = kept->fn_N.data() + first_pair, kfs = kept->fs_N.data() + first_pair;
        kcn = kept->cn_Ns_per_m.data() + first_pair, kcs = kept->cs_Ns_per_m.data() + first_pair;
    }
    std::int64_t* failed = block.failed.data() + at;
    // A copy the loop's stores cannot alias, so that its constants stay in registers.
    const bonds::LawParams law = law_params;
    std::int64_t touching = 0, any_failed = 0;
#pragma omp simd reduction(+ : touching) reduction(| : any_failed)
    for (std::size_t q = 0; q < m; ++q) {
        const bool reaches_past_end = ReachesPast && reaches[q] != 0;
        const bonds::DiscPairKinematics k = bonds::disc_disc_kinematics_from(
            {sep_x[q], sep_y[q]}, {dvx[q], dvy[q]}, spin[q], sum_r[q], dist[q], inverse_dist[q]);
        const bool bonded = intact[q] != 0;
        const SelectedForce f = select_pair_force(law, k.kin.delta_m, k.kin.sum_radii_m, k.kin.vn_m_per_s,
                                                  k.kin.vt_m_per_s, dt_s, es[q], bonded);
        // A pair that does not act adds nothing: its forces and dashpots are zero.
        const bool adds = pair_acts(bonded, dist_sq[q], k.kin.sum_radii_m);
        nx[q] = reaches_past_end ? knx[q] : k.frame.n.x;
        ny[q] = reaches_past_end ? kny[q] : k.frame.n.y;
        fn[q] = reaches_past_end ? kfn[q] : adds ? f.fn_N : 0.0;
        fs[q] = reaches_past_end ? kfs[q] : adds ? f.fs_N : 0.0;
        cn[q] = reaches_past_end ? kcn[q] : adds ? f.cn_Ns_per_m : 0.0;
        cs[q] = reaches_past_end ? kcs[q] : adds ? f.cs_Ns_per_m : 0.0;
        es[q] = reaches_past_end ? es[q] : adds ? f.es_N : 0.0;
        failed[q] = reaches_past_end ? 0 : f.failed;
        any_failed |= failed[q];
        touching += !reaches_past_end & adds & (k.kin.delta_m > 0.0);
    }
    block.touching_pairs += touching;
    block.any_failed |= any_failed != 0;
}

// The tile's m pairs' forces into the ring's records from `slot` on (no wrap within).
void store_pair_records(const PairBlock& block, std::size_t m, PairRing& ring, std::size_t slot) {
    std::size_t q = 0;
#if SOILBIN_GATHER6
    for (; q + 8 <= m; q += 8) {
        __m512d in[kPairFields];
        for (int f = 0; f < kPairFields; ++f) in[f] = _mm512_load_pd(block.forces[f] + q);
        double* rec[8];
        for (std::size_t l = 0; l < 8; ++l) rec[l] = ring[slot + q + l].field;
        scatter6(in, rec);
    }
#endif
    for (; q < m; ++q)
        for (int f = 0; f < kPairFields; ++f) ring[slot + q].field[f] = block.forces[f][q];
}
}  // namespace

void evaluate_pair_block(const bonds::LawParams& law, double dt_s, const DiscRecords& records,
                         const std::int32_t* intact, NeighbourList& list, std::size_t first_pair, std::size_t end_pair,
                         std::size_t end_disc, const PairForces* kept, PairRing& ring, PairBlock& block) {
    const std::size_t n = end_pair - first_pair;
    block.start(n);
    for (std::size_t tile0 = 0, m = 0; tile0 < n; tile0 += m) {
        // A tile ends where the ring wraps round.
        m = std::min({PairBlock::kTile, n - tile0, ring.size() - ring.slot(first_pair + tile0)});
        const std::int32_t* first = list.first_discs() + first_pair + tile0;
        const std::int32_t* second = list.second_discs() + first_pair + tile0;
        for (std::size_t q = 0; q < m; ++q) block.bonded[q] = intact[first_pair + tile0 + q];
        if (kept)
            lay_out_tile<true>(records, first, second, m, end_disc, block);
        else
            lay_out_tile<false>(records, first, second, m, end_disc, block);
        double* es = list.springs_N().data() + first_pair + tile0;
        if (kept)
            evaluate_tile<true>(law, dt_s, es, first_pair + tile0, m, kept, block, tile0);
        else
            evaluate_tile<false>(law, dt_s, es, first_pair + tile0, m, kept, block, tile0);
        store_pair_records(block, m, ring, ring.slot(first_pair + tile0));
    }
}

void evaluate_listed_pairs(const bonds::LawParams& law, double dt_s, const Discs& d, const std::int32_t* intact,
                           NeighbourList& list, const std::int32_t* pairs, std::size_t m, PairBlock& block) {
    block.start(m);
    const DiscFieldArrays arrays(d);
    const double* const* fields = arrays.field;
    std::vector<double>& springs = list.springs_N();
    for (std::size_t q0 = 0; q0 < m; q0 += 8) {
        double di[kDiscFields][8], dj[kDiscFields][8];
        const std::size_t n = std::min<std::size_t>(8, m - q0);
        for (std::size_t l = 0; l < n; ++l) {
            const auto p = static_cast<std::size_t>(pairs[q0 + l]);
            const auto i = static_cast<std::size_t>(list.first_discs()[p]);
            const auto j = static_cast<std::size_t>(list.second_discs()[p]);
            for (int f = 0; f < kDiscFields; ++f) di[f][l] = fields[f][i], dj[f][l] = fields[f][j];
            block.bonded[q0 + l] = intact[p];
            block.springs_N[q0 + l] = springs[p];
        }
        pair_rows(di, dj, n, block.rows, q0);
    }
    evaluate_tile<false>(law, dt_s, block.springs_N, 0, m, nullptr, block, 0);
    for (std::size_t q = 0; q < m; ++q) springs[static_cast<std::size_t>(pairs[q])] = block.springs_N[q];
}

}  // namespace soilbin::reference
