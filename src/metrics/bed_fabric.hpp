#pragma once
// The fabric of a run's bed for summary.json's `fabric` object
// (docs/metrics.md): `initial`, the bonded bed at t = 0 (all its bonds, the
// positions at bonding), and `final`, the bonds still intact at the end at
// the final positions. From the World during a run, or from a results folder.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "metrics/fabric.hpp"
#include "pictures/results_files.hpp"
#include "state/world.hpp"

namespace soilbin::metrics {

// The World's intact bonds at its discs' positions: at t = 0 every bond.
Fabric intact_bond_fabric(const World& world);

// Saved bonds at `discs`' positions: all of them, or only those intact at the end.
Fabric saved_bond_fabric(const pictures::DiscPositions& discs, const std::vector<pictures::SavedBond>& bonds,
                         bool intact_only);

nlohmann::json fabric_json(const Fabric& fabric);
nlohmann::json fabric_summary(const Fabric& initial, const Fabric& final);

// From particles_initial.csv, particles_final.csv and bonds_final.csv.
nlohmann::json fabric_summary(const std::filesystem::path& results_dir);

}  // namespace soilbin::metrics
