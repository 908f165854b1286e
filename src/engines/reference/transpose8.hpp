#pragma once
// Eight vectors of eight doubles turned round (AVX-512 only): how the kernel
// moves between a disc's or a pair's fields side by side and one field of
// eight discs or pairs side by side, with no arithmetic on the numbers.
#if defined(__AVX512F__)
// GCC 12's AVX-512 header warns about its own deliberately undefined
// operands once they are inlined (GCC bug 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop

namespace soilbin::reference {

// in[a][b] -> out[b][a], eight by eight.
[[gnu::always_inline]] inline void transpose8(const __m512d in[8], __m512d out[8]) {
    __m512d t[8], u[4], v[4];
    for (int a = 0; a < 8; a += 2) {
        t[a] = _mm512_unpacklo_pd(in[a], in[a + 1]);      // columns 0, 2, 4, 6 of rows a, a + 1
        t[a + 1] = _mm512_unpackhi_pd(in[a], in[a + 1]);  // columns 1, 3, 5, 7
    }
    const __m512i lo = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
    const __m512i hi = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
    for (int h = 0; h < 2; ++h) {  // rows 0-3, then 4-7
        __m512d* half = h ? v : u;
        const int a = 4 * h;
        half[0] = _mm512_permutex2var_pd(t[a], lo, t[a + 2]);      // column 0 | column 4 of the four rows
        half[2] = _mm512_permutex2var_pd(t[a], hi, t[a + 2]);      // column 2 | column 6
        half[1] = _mm512_permutex2var_pd(t[a + 1], lo, t[a + 3]);  // column 1 | column 5
        half[3] = _mm512_permutex2var_pd(t[a + 1], hi, t[a + 3]);  // column 3 | column 7
    }
    for (int b = 0; b < 4; ++b) {
        out[b] = _mm512_shuffle_f64x2(u[b], v[b], 0x44);
        out[b + 4] = _mm512_shuffle_f64x2(u[b], v[b], 0xee);
    }
}

}  // namespace soilbin::reference
#endif
