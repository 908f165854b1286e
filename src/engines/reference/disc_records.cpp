#include "engines/reference/disc_records.hpp"

#include "engines/reference/transpose8.hpp"

namespace soilbin::reference {

void copy_disc_records(const Discs& d, std::size_t first, std::size_t end, DiscRecords& records) {
    const DiscFieldArrays arrays(d);
    const double* const* fields = arrays.field;
    std::size_t k = first;
#if defined(__AVX512F__)
    // Eight at a time: one load per field, turned round into eight records.
    for (; k + 8 <= end; k += 8) {
        __m512d in[8], out[8];
        for (int f = 0; f < kDiscFields; ++f) in[f] = _mm512_loadu_pd(fields[f] + k);
        in[6] = in[7] = _mm512_setzero_pd();
        transpose8(in, out);
        for (std::size_t l = 0; l < 8; ++l) _mm512_store_pd(records[k + l].field, out[l]);
    }
#endif
    for (; k < end; ++k)
        for (int f = 0; f < kDiscFields; ++f) records[k].field[f] = fields[f][k];
}

}  // namespace soilbin::reference
