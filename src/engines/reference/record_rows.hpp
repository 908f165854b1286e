#pragma once
// Six fields of eight 64-byte records turned round (AVX-512 only): how the
// kernel moves between a disc's or a pair's fields side by side and one field
// of eight discs or pairs side by side, with no arithmetic on the numbers.
#if !defined(SOILBIN_GATHER6) || !defined(SOILBIN_PAIR_SUMS_AVX512)
#error "the kernels' feature switches come from CMakeLists.txt, for the kernels' files alone"
#elif SOILBIN_GATHER6 && !(defined(__AVX512F__) && defined(__AVX512DQ__))
#error "SOILBIN_GATHER6 needs AVX-512 F and DQ where the kernels are built"
#elif SOILBIN_PAIR_SUMS_AVX512 && !(SOILBIN_GATHER6 && defined(__AVX512VL__))
#error "SOILBIN_PAIR_SUMS_AVX512 needs SOILBIN_GATHER6 and AVX-512 VL"
#endif
#if defined(__AVX512F__)
// GCC 12's AVX-512 header warns about its own deliberately undefined
// operands once they are inlined (GCC bug 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop

namespace soilbin::reference {

#if SOILBIN_GATHER6  // the 128-bit inserts and extracts of AVX-512 DQ
// Fields 0-5 of eight 64-byte records (rec[l] points at record l's first
// field) side by side: out[f][l] = rec[l][f]. The records' halves are put
// together by the loads (an insert from memory runs on either vector port),
// so that only ten shuffles are left for the one shuffle port, where an
// eight by eight transpose of the loaded records takes twenty-two.
[[gnu::always_inline]] inline void gather6(const double* const rec[8], __m512d out[6]) {
    const auto halves = [&](int a, int b) {  // records a and b's fields 0-3
        return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(rec[a])), _mm256_load_pd(rec[b]), 1);
    };
    const auto quarters = [&](int a, int b, int c, int d) {  // records a, b, c and d's fields 4-5
        __m512d v = _mm512_castpd128_pd512(_mm_load_pd(rec[a] + 4));
        v = _mm512_insertf64x2(v, _mm_load_pd(rec[b] + 4), 1);
        v = _mm512_insertf64x2(v, _mm_load_pd(rec[c] + 4), 2);
        return _mm512_insertf64x2(v, _mm_load_pd(rec[d] + 4), 3);
    };
    const __m512d a0 = halves(0, 2), a1 = halves(1, 3), a2 = halves(4, 6), a3 = halves(5, 7);
    const __m512d lo01 = _mm512_unpacklo_pd(a0, a1), hi01 = _mm512_unpackhi_pd(a0, a1);  // fields 0, 2 / 1, 3
    const __m512d lo23 = _mm512_unpacklo_pd(a2, a3), hi23 = _mm512_unpackhi_pd(a2, a3);
    out[0] = _mm512_shuffle_f64x2(lo01, lo23, 0x88);  // 128-bit lanes 0, 2 of each
    out[2] = _mm512_shuffle_f64x2(lo01, lo23, 0xdd);  // lanes 1, 3
    out[1] = _mm512_shuffle_f64x2(hi01, hi23, 0x88);
    out[3] = _mm512_shuffle_f64x2(hi01, hi23, 0xdd);
    const __m512d even = quarters(0, 2, 4, 6), odd = quarters(1, 3, 5, 7);
    out[4] = _mm512_unpacklo_pd(even, odd);
    out[5] = _mm512_unpackhi_pd(even, odd);
}

// The inverse of gather6: in[f][l] into fields 0-5 of record l (fields 6
// and 7 are left as they were). Ten shuffles; the stores put the pieces in place.
[[gnu::always_inline]] inline void scatter6(const __m512d in[6], double* const rec[8]) {
    const __m512d lo01 = _mm512_unpacklo_pd(in[0], in[1]), hi01 = _mm512_unpackhi_pd(in[0], in[1]);
    const __m512d lo23 = _mm512_unpacklo_pd(in[2], in[3]), hi23 = _mm512_unpackhi_pd(in[2], in[3]);
    const __m512i first = _mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0);     // 128-bit lanes 0 | 1 of each
    const __m512i second = _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4);  // lanes 2 | 3
    const __m512d r02 = _mm512_permutex2var_pd(lo01, first, lo23), r46 = _mm512_permutex2var_pd(lo01, second, lo23);
    const __m512d r13 = _mm512_permutex2var_pd(hi01, first, hi23), r57 = _mm512_permutex2var_pd(hi01, second, hi23);
    const auto put_halves = [&](__m512d v, int a, int b) {  // fields 0-3 of records a, b
        _mm256_store_pd(rec[a], _mm512_castpd512_pd256(v));
        _mm256_store_pd(rec[b], _mm512_extractf64x4_pd(v, 1));
    };
    put_halves(r02, 0, 2), put_halves(r46, 4, 6), put_halves(r13, 1, 3), put_halves(r57, 5, 7);
    const __m512d even = _mm512_unpacklo_pd(in[4], in[5]), odd = _mm512_unpackhi_pd(in[4], in[5]);
    const auto put_quarters = [&](__m512d v, int a, int b, int c, int d) {  // fields 4-5 of records a-d
        _mm_store_pd(rec[a] + 4, _mm512_castpd512_pd128(v));
        _mm_store_pd(rec[b] + 4, _mm512_extractf64x2_pd(v, 1));
        _mm_store_pd(rec[c] + 4, _mm512_extractf64x2_pd(v, 2));
        _mm_store_pd(rec[d] + 4, _mm512_extractf64x2_pd(v, 3));
    };
    put_quarters(even, 0, 2, 4, 6), put_quarters(odd, 1, 3, 5, 7);
}
#endif

}  // namespace soilbin::reference
#endif
