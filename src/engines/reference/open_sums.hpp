#pragma once
// The load sums a thread has open during its sweep: from the block it is on to
// the farthest disc that block's pairs reach (NeighbourList::max_span). Disc k
// lives in slot k mod the ring's size, so that the sums stay in cache instead
// of streaming a whole bin's worth through memory each step.
#include <bit>
#include <vector>

#include "engines/common/disc_loads.hpp"

namespace soilbin::reference {

class OpenSums {
public:
    // Room for `window` consecutive discs.
    void reserve(std::size_t window) {
        const std::size_t size = std::bit_ceil(window);
        if (slots_.size() != size) slots_.assign(size, LoadSum{});
        mask_ = size - 1;
    }
    LoadSum& operator[](std::size_t k) { return slots_[k & mask_]; }
    const LoadSum& operator[](std::size_t k) const { return slots_[k & mask_]; }

private:
    std::vector<LoadSum> slots_;
    std::size_t mask_ = 0;
};

}  // namespace soilbin::reference
