#pragma once
// The load sums a thread has open during its sweep, a ring over the discs its
// pairs reach (disc_ring.hpp).
#include "engines/common/disc_loads.hpp"
#include "engines/reference/disc_ring.hpp"

namespace soilbin::reference {

using OpenSums = DiscRing<LoadSum>;

}  // namespace soilbin::reference
