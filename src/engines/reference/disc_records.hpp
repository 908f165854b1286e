#pragma once
// Each disc's kinematic state in one 64-byte record, so that the pair loop
// fetches a disc with one load instead of six gathers (one per array); eight
// such loads turned round (transposed) give the loop its per-pair rows
// (pair_block.cpp). The records are copied from the Discs arrays as a step
// goes (the arrays stay the state, so a record is never out of date), into a
// small ring per thread that holds the discs the sweep's pairs reach
// (disc_ring.hpp), so that the copies stay in cache. Only loads, stores and
// rearrangements: the numbers are the arrays' own.
#include <cstddef>

#include "engines/reference/disc_ring.hpp"
#include "state/world.hpp"

namespace soilbin::reference {

// The fields the pair loop reads, in a record's order.
enum DiscField { kX, kY, kVx, kVy, kW, kR, kDiscFields };

// The Discs arrays behind each field, in that order.
struct DiscFieldArrays {
    const double* field[kDiscFields];
    explicit DiscFieldArrays(const Discs& d)
        : field{d.x_m.data(),        d.y_m.data(),         d.vx_m_per_s.data(),
                d.vy_m_per_s.data(), d.w_rad_per_s.data(), d.r_m.data()} {}
};

struct alignas(64) DiscRecord {
    double field[8];  // a DiscField's value (m, m/s, rad/s), two spare
};

// The records of the discs a thread's pairs reach.
using DiscRecords = DiscRing<DiscRecord>;

// Discs [first, end) of `d` into their records.
void copy_disc_records(const Discs& d, std::size_t first, std::size_t end, DiscRecords& records);

}  // namespace soilbin::reference
