#pragma once
// summary.json: what a run did, in numbers a script can rely on (docs/outputs.md).
#include <cstdint>

#include <nlohmann/json.hpp>

#include "engines/engine.hpp"
#include "metrics/fabric.hpp"
#include "observers/timeseries_csv.hpp"
#include "simulation/prepare_packing.hpp"

namespace soilbin {

struct RunTiming {
    double wall_time_s = 0;  // the run itself, settling excluded
    double settle_wall_time_s = 0;
    int threads = 1;
    std::int64_t steps_before = 0;  // steps a resumed run's checkpoint had done: not in this wall time
};

// summary.json's "packing": how the bed was made (a lab test's specimen too).
nlohmann::json packing_json(const Scenario& scenario, const PackingReport& packing, double settle_wall_time_s);

// `initial_fabric` is the bed's at t = 0 (the World has moved on since); the
// final fabric is the engine's World's intact bonds.
nlohmann::json summary_json(const Scenario& scenario, const Engine& engine, const PackingReport& packing,
                            const TimeseriesRecorder& timeseries, const RunTiming& timing,
                            const metrics::Fabric& initial_fabric);

}  // namespace soilbin
