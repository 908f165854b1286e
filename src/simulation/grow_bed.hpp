#pragma once
// A grown bed (packing.kind = "grown"): the random loose start of
// packing/packing.hpp grown to full size. The radii grow in small stages
// from packing.grow_start_ratio of their full value to the full value over
// packing.grow_s, without gravity, with the settling friction and a dashpot
// to ground that keeps the discs from flying apart. Each disc jams where chance put it, so the bed has no
// lattice, and no direction is singled out: gravity acts only afterwards.
// The engine is made afresh at each stage, since its lists depend on the radii.
#include <string_view>

#include "observers/progress.hpp"
#include "scenario/scenario.hpp"
#include "state/world.hpp"

namespace soilbin {

// Grows `world`'s discs to their full radii (packing.diameters_m by type) and
// returns the world with the discs at rest, stepped on the named engine
// (make_engine); `steps` counts the steps taken.
World grow_bed(const Scenario& scenario, World world, std::string_view engine, std::int64_t& steps, Progress& progress);

}  // namespace soilbin
