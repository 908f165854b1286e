#pragma once
// Sizes a rebuild's array with room to spare. The counts change a little at
// every rebuild; an array moved to fresh memory each time it grows pays page
// faults at every rebuild.
#include <vector>

namespace soilbin::reference {

template <class T>
void resize_with_room(std::vector<T>& v, std::size_t n) {
    if (v.capacity() < n) v.reserve(n + n / 8);
    v.resize(n);
}

}  // namespace soilbin::reference
