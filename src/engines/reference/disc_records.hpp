#pragma once
// Each disc's kinematic state in one 64-byte record, so that the pair loop
// fetches a disc with one load instead of six gathers (one per array); eight
// such loads turned round (transposed) give the loop its per-pair rows
// (pair_block.cpp). The records are copied from the Discs arrays as a step
// goes (the arrays stay the state, so a record is never out of date), into a
// small ring per thread that holds the discs the sweep's pairs reach (like
// open_sums.hpp), so that the copies stay in cache. Only loads, stores and
// rearrangements: the numbers are the arrays' own.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "state/world.hpp"

namespace soilbin::reference {

// The fields the pair loop reads, in a record's order.
enum DiscField { kX, kY, kVx, kVy, kW, kR, kDiscFields };

struct alignas(64) DiscRecord {
    double field[8];  // a DiscField's value (m, m/s, rad/s), two spare
};

// The records of a window of consecutive discs: disc k in slot k mod the ring's size.
class DiscRing {
public:
    // Room for `window` consecutive discs.
    void reserve(std::size_t window) {
        const std::size_t size = std::bit_ceil(std::max<std::size_t>(window, 8));
        if (slots_.size() != size) slots_.assign(size, DiscRecord{});
        mask_ = size - 1;
    }
    // Discs [first, end) of `d` into their slots.
    void copy(const Discs& d, std::size_t first, std::size_t end);
    const DiscRecord& operator[](std::size_t k) const { return slots_[k & mask_]; }

private:
    std::vector<DiscRecord> slots_;
    std::size_t mask_ = 0;
};

}  // namespace soilbin::reference
