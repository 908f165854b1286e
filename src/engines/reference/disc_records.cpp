#include "engines/reference/disc_records.hpp"

#include "engines/reference/record_rows.hpp"

namespace soilbin::reference {

void copy_disc_records(const Discs& d, std::size_t first, std::size_t end, DiscRecords& records) {
    const DiscFieldArrays arrays(d);
    const double* const* fields = arrays.field;
    std::size_t k = first;
#if SOILBIN_GATHER6
    // Eight at a time: one load per field, turned round into eight records.
    for (; k + 8 <= end; k += 8) {
        __m512d in[kDiscFields];
        for (int f = 0; f < kDiscFields; ++f) in[f] = _mm512_loadu_pd(fields[f] + k);
        double* rec[8];
        for (std::size_t l = 0; l < 8; ++l) rec[l] = records[k + l].field;
        scatter6(in, rec);
    }
#endif
    for (; k < end; ++k)
        for (int f = 0; f < kDiscFields; ++f) records[k].field[f] = fields[f][k];
}

}  // namespace soilbin::reference
