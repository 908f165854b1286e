#pragma once
// One group's pairs (disc_neighbours.hpp) through the shared law, the group's
// sixteen discs side by side: slot by slot, each lane takes its disc's next
// pair through bonds::disc_disc_kinematics and the branch-free law
// (select_law.hpp), and adds the load to its own disc's sum only. The lanes
// do the scalar operations in the scalar order, and each disc sees its pairs
// in ascending order of the other disc, so every sum has the bits of a plain
// pair-by-pair loop.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bonds/contact_law.hpp"
#include "engines/reference/disc_neighbours.hpp"
#include "state/world.hpp"

namespace soilbin::reference {

constexpr std::size_t kLanes = DiscNeighbours::kLanes;

// The group's discs' own state, lane by lane (a lane past the last disc repeats it).
struct alignas(64) LaneDiscs {
    double x[kLanes], y[kLanes], vx[kLanes], vy[kLanes], w[kLanes], r[kLanes];
};

// The group's running load sums: engines/common/disc_loads.hpp's LoadSum, lane by lane.
struct alignas(64) LaneSums {
    double fx[kLanes], fy[kLanes], torque[kLanes];
    double xx[kLanes], xy[kLanes], yy[kLanes], xw[kLanes], yw[kLanes], ww[kLanes];
};

// A bond that broke this step, seen from its first disc: the entry, and a bonds::FailureMode.
struct EntryFailure {
    std::size_t entry;
    std::int32_t mode;
};

// Adds group g's pairs to `sums` (opened with the body loads) and advances
// the entries' springs and intact flags. Failures are appended to `failures`;
// returns the number of touching pairs (both counted from a pair's first
// disc). With `implicit`, the dashpot terms go into the damping matrices too
// (bonds/implicit_damping.hpp).
std::size_t add_group_pairs(const bonds::LawParams& law, double dt_s, bool implicit, const Discs& discs,
                            DiscNeighbours& neighbours, std::size_t g, const LaneDiscs& own, LaneSums& sums,
                            std::vector<EntryFailure>& failures);

}  // namespace soilbin::reference
