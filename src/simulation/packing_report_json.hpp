#pragma once
// The packing report as JSON, every field by its name: the header of a shared
// bed and of a checkpoint.
#include <nlohmann/json.hpp>

#include "simulation/prepare_packing.hpp"

namespace soilbin {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PackingReport, initial_discs, trimmed_discs, carved_discs, initial_max_overlap_m,
                                   relax_steps, settle_time_s, settle_steps, grow_steps, settled,
                                   ke_per_disc_at_bonding_J, surface_top_m, bonds_installed)

}  // namespace soilbin
