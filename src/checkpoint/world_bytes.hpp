#pragma once
// A World in byte_archive.hpp's layout, bit for bit: a checkpoint's two
// Worlds and a shared bed (simulation/shared_bed.hpp) are written with these.
// The tools apart: a checkpoint keeps their state, a shared bed makes them
// afresh from its run's scenario.
#include <vector>

#include "checkpoint/byte_archive.hpp"
#include "state/world.hpp"

namespace soilbin {

// The discs (every array), the bonds (discs, state, failure time, spring), the
// clock and the contact counts: everything but the tools.
void put_world_state(ByteWriter& out, const World& world);
// Throws std::invalid_argument, naming in.source(), where the arrays disagree
// or a bond is not one of these discs.
World get_world_state(ByteReader& in);

// Each tool's pose, velocity and what it felt (its settings come from the scenario).
void put_tools_state(ByteWriter& out, const std::vector<Tool>& tools);
// Into tools made from the scenario; throws where the counts differ.
void get_tools_state(ByteReader& in, std::vector<Tool>& tools);

}  // namespace soilbin
