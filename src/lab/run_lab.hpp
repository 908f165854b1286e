#pragma once
// A lab test from its scenario to its results folder: the specimen prepared
// in its mould (or read from a shared bed), the test of lab.kind on it, then
//   summary.json        "lab": the test's numbers; the specimen and its packing
//   lab_curve.csv       the curve, a row per sample (columns with units)
//   plots/lab_curve.png the curve drawn
//   particles_initial.csv  the specimen at bonding
//   particles_final.csv, bonds_final.csv  the (last) test's specimen at its end
//   scenario.toml       the scenario as run
#include <nlohmann/json.hpp>

#include "simulation/run_simulation.hpp"

namespace soilbin::lab {

nlohmann::json run_lab(const Scenario& scenario, const RunOptions& options, Progress& progress);

}  // namespace soilbin::lab
