#include "engines/reference/disc_records.hpp"

#include "engines/reference/transpose8.hpp"

namespace soilbin::reference {

void DiscRing::copy(const Discs& d, std::size_t first, std::size_t end) {
    const double* fields[kDiscFields] = {d.x_m.data(),        d.y_m.data(),         d.vx_m_per_s.data(),
                                         d.vy_m_per_s.data(), d.w_rad_per_s.data(), d.r_m.data()};
    const auto copy_one = [&](std::size_t k) {
        for (int f = 0; f < kDiscFields; ++f) slots_[k & mask_].field[f] = fields[f][k];
    };
    std::size_t k = first;
#if defined(__AVX512F__)
    // Eight at a time from a multiple of eight, whose slots lie side by side.
    for (; k < end && k % 8 != 0; ++k) copy_one(k);
    for (; k + 8 <= end; k += 8) {
        __m512d in[8], out[8];
        for (int f = 0; f < kDiscFields; ++f) in[f] = _mm512_loadu_pd(fields[f] + k);
        in[6] = in[7] = _mm512_setzero_pd();
        transpose8(in, out);
        for (std::size_t l = 0; l < 8; ++l) _mm512_store_pd(slots_[(k + l) & mask_].field, out[l]);
    }
#endif
    for (; k < end; ++k) copy_one(k);
}

}  // namespace soilbin::reference
