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

// Disc k's pairs, one after the other, its side of each (bonds/pair_side_load.hpp).
template <bool Implicit>
void add_disc_pairs(const PairIncidence& incidence, const PairRing& ring, double r, std::size_t k, BlockLoads& loads) {
    LoadSum sum = loads.get(k);
    incidence.for_each_pair(k, [&](std::size_t slot, bool second) {
        const double* f = ring[slot].field;
        bonds::add_pair_side(sum, f[kNx], f[kNy], f[kFn], f[kFs], f[kCn], f[kCs], r, second, Implicit);
    });
    loads.set(k, sum);
}

#if SOILBIN_PAIR_SUMS_AVX512
inline __m512d flip_sign(__m512d a, __mmask8 where) {
    const __m512i sign = _mm512_set1_epi64(static_cast<long long>(0x8000000000000000ull));
    const __m512i bits = _mm512_castpd_si512(a);
    return _mm512_castsi512_pd(_mm512_mask_xor_epi64(bits, where, bits, sign));
}

// Eight discs' values side by side, for bonds::add_pair_side: each operator
// is the double's, lane by lane.
struct Lanes {
    __m512d v;
};
inline Lanes operator+(Lanes a, Lanes b) { return {_mm512_add_pd(a.v, b.v)}; }
inline Lanes operator-(Lanes a, Lanes b) { return {_mm512_sub_pd(a.v, b.v)}; }
inline Lanes operator*(Lanes a, Lanes b) { return {_mm512_mul_pd(a.v, b.v)}; }
inline Lanes operator-(Lanes a) { return {flip_sign(a.v, 0xff)}; }
inline Lanes negated_where(Lanes a, __mmask8 where) { return {flip_sign(a.v, where)}; }

struct LaneSums {
    Lanes fx_N, fy_N, torque_Nm;
    struct {
        Lanes xx, xy, yy, xw, yw, ww;
    } damping;
};

// Group g's discs in `lanes` at once: add_disc_pairs lane by lane. (Inlined,
// as GCC does by itself when the sums are written out in intrinsics.)
template <bool Implicit>
[[gnu::always_inline]] inline void add_group_pairs(const PairIncidence& incidence, const PairRing& ring,
                                                   const double* r_m, std::size_t g, __mmask8 lanes,
                                                   BlockLoads& loads) {
    const std::size_t o = g * kLanes - loads.base;
    const Lanes r{_mm512_maskz_loadu_pd(lanes, r_m + g * kLanes)};
    LaneSums s{{_mm512_load_pd(loads.fx_N + o)},
               {_mm512_load_pd(loads.fy_N + o)},
               {_mm512_load_pd(loads.torque_Nm + o)},
               {{_mm512_load_pd(loads.xx + o)},
                {_mm512_load_pd(loads.xy + o)},
                {_mm512_load_pd(loads.yy + o)},
                {_mm512_load_pd(loads.xw + o)},
                {_mm512_load_pd(loads.yw + o)},
                {_mm512_load_pd(loads.ww + o)}}};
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
        bonds::add_pair_side(s, Lanes{f[kNx]}, Lanes{f[kNy]}, Lanes{f[kFn]}, Lanes{f[kFs]}, Lanes{f[kCn]},
                             Lanes{f[kCs]}, r, second, Implicit);
    }
    _mm512_mask_storeu_pd(loads.fx_N + o, lanes, s.fx_N.v);
    _mm512_mask_storeu_pd(loads.fy_N + o, lanes, s.fy_N.v);
    _mm512_mask_storeu_pd(loads.torque_Nm + o, lanes, s.torque_Nm.v);
    if (!Implicit) return;
    _mm512_mask_storeu_pd(loads.xx + o, lanes, s.damping.xx.v);
    _mm512_mask_storeu_pd(loads.xy + o, lanes, s.damping.xy.v);
    _mm512_mask_storeu_pd(loads.yy + o, lanes, s.damping.yy.v);
    _mm512_mask_storeu_pd(loads.xw + o, lanes, s.damping.xw.v);
    _mm512_mask_storeu_pd(loads.yw + o, lanes, s.damping.yw.v);
    _mm512_mask_storeu_pd(loads.ww + o, lanes, s.damping.ww.v);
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
    if (implicit)
        add_pair_sums<true>(incidence, ring, r_m, first, end, loads);
    else
        add_pair_sums<false>(incidence, ring, r_m, first, end, loads);
}

}  // namespace soilbin::reference
