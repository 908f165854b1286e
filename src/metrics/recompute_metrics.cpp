#include "metrics/recompute_metrics.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include "metrics/bed_fabric.hpp"
#include "metrics/failure_metrics.hpp"
#include "metrics/metrics_input.hpp"
#include "observers/atomic_file.hpp"

namespace soilbin::metrics {

namespace fs = std::filesystem;

namespace {
// Every file the metrics read, checked up front so that one message names all that are missing.
void require_inputs(const fs::path& dir) {
    if (!fs::is_directory(dir)) throw std::invalid_argument(dir.string() + ": no such results folder");
    std::string missing;
    for (const char* name :
         {"scenario.toml", "particles_initial.csv", "particles_final.csv", "bonds_final.csv", "summary.json"})
        if (!fs::is_regular_file(dir / name)) missing += (missing.empty() ? "" : ", ") + (dir / name).string();
    if (!missing.empty()) throw std::invalid_argument(dir.string() + ": not a results folder, missing " + missing);
}
}  // namespace

RecomputedMetrics recompute_metrics(const fs::path& dir) {
    require_inputs(dir);
    const fs::path summary_file = dir / "summary.json";
    nlohmann::json summary;
    {
        std::ifstream in(summary_file);
        summary = nlohmann::json::parse(in, nullptr, false);
    }
    if (!summary.is_object()) throw std::runtime_error(summary_file.string() + ": not a JSON object");
    RecomputedMetrics recomputed{failure_metrics(metrics_input(dir)), fabric_summary(dir)};
    summary["metrics"] = recomputed.metrics;
    summary["fabric"] = recomputed.fabric;
    // As the run writes it (run_simulation): keys sorted, two-space indent.
    write_file_atomically(summary_file, summary.dump(2) + "\n");
    return recomputed;
}

}  // namespace soilbin::metrics
