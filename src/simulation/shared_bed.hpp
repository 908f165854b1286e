#pragma once
// A prepared bed saved whole, for runs that differ only in what comes after
// bonding (d_c, C, k_t, the run's length and outputs) to start from one
// settling: a d_c sweep settles each seed's bed once. The file holds the
// World at bonding bit for bit (discs, bonds with their springs) and the
// packing report; the tools are made afresh from the run's scenario.
//
// The bed key names what the bed depends on: the scenario as run (overrides
// applied, a packing file's contents included) less the keys that only act
// once the bed is bonded (kAfterBondingKeys). Two runs with one key share a
// bed, and a run from the shared bed writes the same bytes as its own.
#include <filesystem>
#include <string>
#include <vector>

#include "simulation/prepare_packing.hpp"

namespace soilbin {

// The keys no part of preparing a bed reads: the tension spring and its
// dashpot, cohesion and d_c act on bonds only, and none exists while the bed
// settles; the rest describe the run after t = 0 or another engine.
extern const std::vector<std::string> kAfterBondingKeys;

std::string bed_key(const std::filesystem::path& scenario_file, const std::vector<std::string>& overrides);

struct SharedBed {
    PreparedPacking prepared;
    double settle_wall_time_s = 0.0;  // what preparing it took, when it was made
};

// Written whole (atomic_file.hpp).
void write_shared_bed(const std::filesystem::path& file, const std::string& key, const PreparedPacking& prepared,
                      double settle_wall_time_s);

// Throws std::runtime_error where the file is not a bed or holds another key's bed.
SharedBed read_shared_bed(const std::filesystem::path& file, const std::string& key, const Scenario& scenario);

}  // namespace soilbin
