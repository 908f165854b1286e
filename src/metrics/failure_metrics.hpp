#pragma once
// The failure metrics of a run, the `metrics` object of summary.json
// (docs/metrics.md): per tool its failure zone, failure plane, surface heave,
// loosening, work and mean power; and the broken share outside all zones.
#include <nlohmann/json.hpp>

#include "metrics/metrics_input.hpp"

namespace soilbin::metrics {

struct MetricsSettings {
    double cell_m = 0.01;           // grid cell, about 1 cm
    double failed_threshold = 0.5;  // a cell fails at this broken share of its bonds
};

nlohmann::json failure_metrics(const MetricsInput& input, const MetricsSettings& settings = {});

}  // namespace soilbin::metrics
