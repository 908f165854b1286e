#pragma once
// What the failure metrics read (docs/metrics.md): the bed at bonding time and
// at the end, the bonds, and each tool at its start pose with its work. Built
// from the final World at the end of a run, or from a results folder, so that
// the metrics can be recomputed from the saved files alone.
#include <filesystem>
#include <string>
#include <vector>

#include "pictures/results_files.hpp"
#include "scenario/scenario.hpp"
#include "state/world.hpp"

namespace soilbin::metrics {

struct ToolAtStart {
    std::string name;
    std::vector<std::vector<Vec2>> pieces_m;  // convex pieces, counter-clockwise, at the start pose
    MotionSettings motion;
    double work_J = 0.0;  // work done on the soil over the run
};

struct MetricsInput {
    double bin_width_m = 0.0;
    pictures::DiscPositions initial;         // at bonding time (t = 0)
    pictures::DiscPositions final;           // at the end of the run
    std::vector<pictures::SavedBond> bonds;  // i, j index the discs
    std::vector<ToolAtStart> tools;
    double simulated_time_s = 0.0;
};

pictures::DiscPositions disc_positions(const Discs& discs);

// Each tool of the scenario at its start pose (t = 0), its work still 0.
std::vector<ToolAtStart> tools_at_start_pose(const Scenario& scenario);

// At the end of a run: `initial` is the bed at bonding time.
MetricsInput metrics_input(const Scenario& scenario, const pictures::DiscPositions& initial, const World& world);

// From a results folder: scenario.toml, particles_initial.csv, particles_final.csv,
// bonds_final.csv and summary.json (for the work and the simulated time).
MetricsInput metrics_input(const std::filesystem::path& results_dir);

}  // namespace soilbin::metrics
