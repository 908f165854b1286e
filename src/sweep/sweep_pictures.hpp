#pragma once
// What a person looks at after a sweep: each headline metric against each
// varied key, mean with error bars of one sd over the seeds (plots/), and the
// final picture of each grid point's first seed, labelled (montage.png: the
// paper's Fig. 13 from a d_c sweep).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/sweep_plan.hpp"

namespace soilbin::sweep {

// The headline metrics, as column names; '*' stands for a tool's name.
extern const std::vector<std::string> kHeadlineMetrics;

// Writes plots/<metric>_vs_<key>.png from sweep.json's grid points (`tables`,
// as sweep_tables() makes it); returns the files written.
std::vector<std::filesystem::path> write_sweep_plots(const Plan& plan, const nlohmann::json& tables,
                                                     const std::filesystem::path& out_dir);

// Writes montage.png from the grid points whose first seed has run; returns
// its path, or an empty one where none has or the grid has over 26 points.
std::filesystem::path write_sweep_montage(const Plan& plan, const std::filesystem::path& out_dir);

}  // namespace soilbin::sweep
