#pragma once
// A generated bed's discs numbered strip by strip: the bin cut into vertical
// strips a few diameters wide, left to right, each numbered from the floor
// up. A disc's neighbours then lie within about one strip's count of discs of
// it in number, instead of a whole row of the bin, so that the reference
// kernel's window of recent discs and pairs (engines/reference/disc_ring.hpp)
// stays in the fastest cache (docs/reference-kernel.md). The numbering is only an
// order: the physics is the same, but each disc's sum takes its pairs in the
// order of its neighbours' numbers, so the last bits of a run depend on it.
#include "state/world.hpp"

namespace soilbin {

// The strips' width, m: three of the largest diameter.
double strip_width_m(const Discs& discs);

// Renumbers `discs` strip by strip (strips of `strip_width_m` from the
// leftmost disc centre; within a strip by height, then by the old number).
void order_in_strips(Discs& discs, double strip_width_m);

}  // namespace soilbin
