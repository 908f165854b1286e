#pragma once
// `soilbin metrics RESULTS_DIR`: the failure metrics and the fabric recomputed
// from a results folder's saved files, without re-running the physics, and
// written back into its summary.json (docs/metrics.md).
#include <filesystem>

#include <nlohmann/json.hpp>

namespace soilbin::metrics {

struct RecomputedMetrics {
    nlohmann::json metrics, fabric;
};

// Recomputes the metrics and the fabric and replaces the "metrics" and
// "fabric" objects of summary.json, keeping its other keys; the file is
// rewritten whole (a temporary, then a rename), so an interruption leaves the
// old one. Returns the new objects. Throws std::invalid_argument naming the
// folder or the files it lacks, std::runtime_error for a malformed file.
RecomputedMetrics recompute_metrics(const std::filesystem::path& results_dir);

}  // namespace soilbin::metrics
