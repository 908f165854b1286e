#pragma once
// From a scenario to the bonded bed a run starts from (sections 2.2-2.3):
// initial packing (a grown bed's radii grown to full size), overlaps relaxed, deposited under gravity with bonds off
// and without the tools, trimmed to the surface y = 0, the tools cut in,
// settled again, then the special cycle joins every touching pair. Done on a
// DEM engine through the Engine interface (the reference kernel unless told;
// the plain engine gives the same bits) for every run's engine, so that all
// start from the same packing and the same bonds.
#include <string_view>

#include "observers/progress.hpp"
#include "scenario/scenario.hpp"
#include "state/world.hpp"

namespace soilbin {

struct PackingReport {
    std::size_t initial_discs = 0;     // lattice sites or file rows
    std::size_t trimmed_discs = 0;     // removed above the surface after settling
    std::size_t carved_discs = 0;      // removed where the tools go, after settling
    double initial_max_overlap_m = 0;  // before relaxation
    std::int64_t relax_steps = 0;      // steps spent pushing lattice overlaps apart
    double settle_time_s = 0;          // simulated settling time, not part of run.duration_s
    std::int64_t settle_steps = 0;
    std::int64_t grow_steps = 0;  // a grown bed: steps spent growing the radii
    // Whether the last settling met packing.settle_ke_per_disc_J before its
    // time limit; the energy it ended at is the energy at bonding.
    bool settled = false;
    double ke_per_disc_at_bonding_J = 0;
    double surface_top_m = 0;  // highest disc top after trimming
    std::size_t bonds_installed = 0;
};

struct PreparedPacking {
    World world;
    PackingReport report;
};

PreparedPacking prepare_packing(const Scenario& scenario, Progress& progress, std::string_view engine = "reference");

}  // namespace soilbin
