#pragma once
// What a thread keeps of a window of consecutive discs during its sweep: from
// the block it is on to the farthest disc that block's pairs reach
// (NeighbourList::max_span). Disc k lives in slot k mod the ring's size, so
// that the values stay in cache instead of streaming a whole bin's worth
// through memory each step. The disc records (disc_records.hpp) are kept so.
#include <bit>
#include <vector>

namespace soilbin::reference {

template <class T>
class DiscRing {
public:
    // Room for `window` consecutive discs.
    void reserve(std::size_t window) {
        const std::size_t size = std::bit_ceil(window);
        if (slots_.size() != size) slots_.assign(size, T{});
        mask_ = size - 1;
    }
    T& operator[](std::size_t k) { return slots_[k & mask_]; }
    const T& operator[](std::size_t k) const { return slots_[k & mask_]; }

private:
    std::vector<T> slots_;
    std::size_t mask_ = 0;
};

}  // namespace soilbin::reference
