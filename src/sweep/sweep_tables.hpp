#pragma once
// A sweep's tables from its points' summaries: sweep.csv (a row per run),
// sweep_summary.csv (a row per grid point: each scalar's n, mean, sd, min,
// max and the 95% interval of the mean over the seeds) and sweep.json (the
// same, with the command line). Points not yet run are left out and counted.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/sweep_plan.hpp"

namespace soilbin::sweep {

struct SweepTables {
    std::string runs_csv;     // sweep.csv
    std::string summary_csv;  // sweep_summary.csv
    nlohmann::json json;      // sweep.json
    std::size_t points_done = 0;
};

// `summaries[k]` is point k's summary.json, or empty where it has not run.
SweepTables sweep_tables(const Plan& plan, const std::vector<std::optional<nlohmann::json>>& summaries,
                         const std::string& command_line);

}  // namespace soilbin::sweep
