#include "engines/reference/pair_sums.hpp"

#include <algorithm>
#include <cstdint>

#include "engines/reference/record_rows.hpp"  // the feature switches; immintrin.h, its GCC warnings silenced

namespace soilbin::reference {

LoadSum BlockLoads::get(std::size_t k) const {
    const std::size_t s = k - base;
    LoadSum sum;
    sum.fx_N = fx_N[s], sum.fy_N = fy_N[s], sum.torque_Nm = torque_Nm[s];
    sum.damping = {xx[s], xy[s], yy[s], xw[s], yw[s], ww[s]};
    return sum;
}

void BlockLoads::set(std::size_t k, const LoadSum& sum) {
    const std::size_t s = k - base;
    fx_N[s] = sum.fx_N, fy_N[s] = sum.fy_N, torque_Nm[s] = sum.torque_Nm;
    const bonds::DampingMatrix& m = sum.damping;
    xx[s] = m.xx, xy[s] = m.xy, yy[s] = m.yy, xw[s] = m.xw, yw[s] = m.yw, ww[s] = m.ww;
}

void open_block_loads(const Discs& d, std::size_t first, std::size_t end, double gravity_m_per_s2,
                      double global_damping_per_s, BlockLoads& loads) {
    loads.base = first - first % PairIncidence::kLanes;
    if (global_damping_per_s <= 0.0) {  // add_body_load's terms without damping to ground, several discs at once
        const std::size_t o = first - loads.base;
        const double* m = d.m_kg.data() + first;
#pragma omp simd
        for (std::size_t b = 0; b < end - first; ++b) {
            loads.fx_N[o + b] = 0.0, loads.fy_N[o + b] = 0.0 - m[b] * gravity_m_per_s2, loads.torque_Nm[o + b] = 0.0;
            loads.xx[o + b] = loads.xy[o + b] = loads.yy[o + b] = 0.0;
            loads.xw[o + b] = loads.yw[o + b] = loads.ww[o + b] = 0.0;
        }
        return;
    }
    for (std::size_t k = first; k < end; ++k) {
        LoadSum sum;
        add_body_load(sum, d.m_kg[k], d.inertia_kgm2[k], d.velocity(k), d.w_rad_per_s[k], gravity_m_per_s2,
                      global_damping_per_s);
        loads.set(k, sum);
    }
}

namespace {

constexpr std::size_t kLanes = PairIncidence::kLanes;

// Disc k's pairs, one after the other: add_pair_load's terms for its side of each.
template <bool Implicit>
void add_disc_pairs(const PairIncidence& incidence, const PairRing& ring, double r, std::size_t k, BlockLoads& loads) {
    LoadSum sum = loads.get(k);
    bonds::DampingMatrix& m = sum.damping;
    incidence.for_each_pair(k, [&](std::size_t slot, bool second) {
        const double* f = ring[slot].field;
        const double nx = f[kNx], ny = f[kNy], fn = f[kFn], fs = f[kFs];
        const double tx = -ny, ty = nx;  // perp(n)
        const double fx = fs * tx - fn * nx, fy = fs * ty - fn * ny;  // bonds::pair_load's force on i
        sum.fx_N += second ? -fx : fx;
        sum.fy_N += second ? -fy : fy;
        sum.torque_Nm += r * fs;
        if (!Implicit) return;
        const double cn = f[kCn], cs = f[kCs];
        const double cnx = cn * nx, cny = cn * ny, ctx = cs * tx, cty = cs * ty;
        const double lever = second ? -r : r;
        m.xx += cnx * nx, m.xy += cnx * ny, m.yy += cny * ny;
        m.xx += ctx * tx, m.xy += ctx * ty, m.yy += cty * ty;
        m.xw += ctx * lever, m.yw += cty * lever, m.ww += cs * lever * lever;
    });
    loads.set(k, sum);
}

#if SOILBIN_PAIR_SUMS_AVX512
inline __m512d flip_sign(__m512d a, __mmask8 where) {
    const __m512i sign = _mm512_set1_epi64(static_cast<long long>(0x8000000000000000ull));
    const __m512i bits = _mm512_castpd_si512(a);
    return _mm512_castsi512_pd(_mm512_mask_xor_epi64(bits, where, bits, sign));
}

// Group g's discs in `lanes` at once: add_disc_pairs lane by lane.
template <bool Implicit>
void add_group_pairs(const PairIncidence& incidence, const PairRing& ring, const double* r_m, std::size_t g,
                     __mmask8 lanes, BlockLoads& loads) {
    const std::size_t o = g * kLanes - loads.base;
    const __m512d r = _mm512_maskz_loadu_pd(lanes, r_m + g * kLanes);
    __m512d fx = _mm512_load_pd(loads.fx_N + o), fy = _mm512_load_pd(loads.fy_N + o);
    __m512d torque = _mm512_load_pd(loads.torque_Nm + o);
    __m512d xx = _mm512_load_pd(loads.xx + o), xy = _mm512_load_pd(loads.xy + o), yy = _mm512_load_pd(loads.yy + o);
    __m512d xw = _mm512_load_pd(loads.xw + o), yw = _mm512_load_pd(loads.yw + o), ww = _mm512_load_pd(loads.ww + o);
    // Each row's slots (incidence), padded with the slot that stays zero;
    // lanes outside the block read a pair of theirs, and are not stored.
    const std::size_t d0 = g * kLanes;
    const __m256i lower = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(incidence.lower_counts() + d0));
    const std::int32_t* slots = incidence.row_slots(g);
    __m256i row = _mm256_setzero_si256();
    for (std::size_t t = 0, rows = incidence.rows(g); t < rows; ++t, slots += kLanes) {
        const __mmask8 second = _mm256_cmpgt_epi32_mask(lower, row);
        row = _mm256_add_epi32(row, _mm256_set1_epi32(1));
        const double* rec[8];
        for (std::size_t l = 0; l < kLanes; ++l) rec[l] = ring[static_cast<std::size_t>(slots[l])].field;
        __m512d f[kPairFields];
        gather6(rec, f);
        const __m512d nx = f[kNx], ny = f[kNy], fn = f[kFn], fs = f[kFs];
        const __m512d tx = flip_sign(ny, 0xff), ty = nx;
        const __m512d fxi = _mm512_sub_pd(_mm512_mul_pd(fs, tx), _mm512_mul_pd(fn, nx));
        const __m512d fyi = _mm512_sub_pd(_mm512_mul_pd(fs, ty), _mm512_mul_pd(fn, ny));
        fx = _mm512_add_pd(fx, flip_sign(fxi, second));
        fy = _mm512_add_pd(fy, flip_sign(fyi, second));
        torque = _mm512_add_pd(torque, _mm512_mul_pd(r, fs));
        if (!Implicit) continue;
        const __m512d cn = f[kCn], cs = f[kCs];
        const __m512d cnx = _mm512_mul_pd(cn, nx), cny = _mm512_mul_pd(cn, ny);
        const __m512d ctx = _mm512_mul_pd(cs, tx), cty = _mm512_mul_pd(cs, ty);
        const __m512d lever = flip_sign(r, second);
        xx = _mm512_add_pd(xx, _mm512_mul_pd(cnx, nx));
        xy = _mm512_add_pd(xy, _mm512_mul_pd(cnx, ny));
        yy = _mm512_add_pd(yy, _mm512_mul_pd(cny, ny));
        xx = _mm512_add_pd(xx, _mm512_mul_pd(ctx, tx));
        xy = _mm512_add_pd(xy, _mm512_mul_pd(ctx, ty));
        yy = _mm512_add_pd(yy, _mm512_mul_pd(cty, ty));
        xw = _mm512_add_pd(xw, _mm512_mul_pd(ctx, lever));
        yw = _mm512_add_pd(yw, _mm512_mul_pd(cty, lever));
        ww = _mm512_add_pd(ww, _mm512_mul_pd(_mm512_mul_pd(cs, lever), lever));
    }
    _mm512_mask_storeu_pd(loads.fx_N + o, lanes, fx);
    _mm512_mask_storeu_pd(loads.fy_N + o, lanes, fy);
    _mm512_mask_storeu_pd(loads.torque_Nm + o, lanes, torque);
    if (!Implicit) return;
    _mm512_mask_storeu_pd(loads.xx + o, lanes, xx);
    _mm512_mask_storeu_pd(loads.xy + o, lanes, xy);
    _mm512_mask_storeu_pd(loads.yy + o, lanes, yy);
    _mm512_mask_storeu_pd(loads.xw + o, lanes, xw);
    _mm512_mask_storeu_pd(loads.yw + o, lanes, yw);
    _mm512_mask_storeu_pd(loads.ww + o, lanes, ww);
}
#endif

template <bool Implicit>
void add_pair_sums(const PairIncidence& incidence, const PairRing& ring, const double* r_m, std::size_t first,
                   std::size_t end, BlockLoads& loads) {
#if SOILBIN_PAIR_SUMS_AVX512
    for (std::size_t g = first / kLanes; g * kLanes < end; ++g) {
        const std::size_t lo = std::max(first, g * kLanes), hi = std::min(end, (g + 1) * kLanes);
        const auto lanes = static_cast<__mmask8>(((1u << (hi - lo)) - 1) << (lo - g * kLanes));
        add_group_pairs<Implicit>(incidence, ring, r_m, g, lanes, loads);
    }
#else
    for (std::size_t k = first; k < end; ++k) add_disc_pairs<Implicit>(incidence, ring, r_m[k], k, loads);
#endif
}

}  // namespace

void add_pair_sums(const PairIncidence& incidence, const PairRing& ring, const double* r_m, std::size_t first,
                   std::size_t end, bool implicit, BlockLoads& loads) {
    if (implicit) add_pair_sums<true>(incidence, ring, r_m, first, end, loads);
    else add_pair_sums<false>(incidence, ring, r_m, first, end, loads);
}

}  // namespace soilbin::reference
