#pragma once
// Initial disc arrangements, before settling (simulation/prepare_packing.hpp).
#include "scenario/scenario.hpp"
#include "state/world.hpp"

namespace soilbin {

// A triangular lattice filling the bin up to packing.fill_height_m above the
// floor, centre spacing packing.spacing_m (default: the largest diameter, so
// that no two discs overlap), element types drawn in the exact proportions of
// packing.fractions and shuffled with run.seed. The tools are not there yet:
// the bed is deposited without them and they are cut in afterwards
// (simulation/prepare_packing.cpp).
Discs lattice_packing(const Scenario& scenario);

// The random loose start of a grown bed: grown_disc_count discs (enough to
// cover packing.solid_fraction of the bin's width times packing.fill_height_m
// at full size), types in the exact proportions of packing.fractions, placed
// one by one at uniform random positions where they overlap no other disc,
// with radii packing.grow_start_ratio of their full ones. The radii are then
// grown to full size (simulation/grow_bed.hpp): the discs jam where chance
// put them, in no lattice. Throws if a disc finds no room.
Discs grown_start(const Scenario& scenario);
std::size_t grown_disc_count(const Scenario& scenario);

// Rows of touching discs, one largest diameter apart, each starting at a
// random offset, types drawn independently with packing.fractions and
// run.seed. Dropped under gravity they fall into each other's pockets and form
// a dense disordered bed with contacts inside and across rows (the default of
// the paper scenarios, docs/paper-reconstruction.md).
Discs rows_packing(const Scenario& scenario);

// Discs read from packing.file (CSV with header x_m,y_m,r_m and optionally
// vx_m_per_s, vy_m_per_s, w_rad_per_s, prescribed); each radius must be one of
// packing.diameters_m / 2. A prescribed disc (1) keeps its velocity
// whatever the forces, settling included: a way to load a case slowly. Throws ScenarioError naming the file and
// line of a bad row.
Discs file_packing(const Scenario& scenario);

Discs initial_packing(const Scenario& scenario);

// Removes the discs that overlap any of the tools (as a shank inserted into
// the soil displaces it); returns how many.
std::size_t remove_discs_in_tools(Discs& discs, const std::vector<Tool>& tools);

}  // namespace soilbin
