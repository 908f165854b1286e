#include "simulation/run_simulation.hpp"

#include <chrono>
#include <cmath>

#include <omp.h>

#include "engines/engine.hpp"
#include "observers/atomic_file.hpp"
#include "observers/final_state_csv.hpp"
#include "observers/progress.hpp"
#include "observers/snapshots.hpp"
#include "observers/summary_json.hpp"
#include "observers/timeseries_csv.hpp"
#include "simulation/prepare_packing.hpp"

namespace soilbin {

namespace {
double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

nlohmann::json run_simulation(const Scenario& s, const RunOptions& options) {
    omp_set_num_threads(options.threads);
    Progress progress(options.show_progress);
    // Refuse an unknown engine before minutes of settling, with an empty world.
    make_engine(options.engine, s, World{});

    const auto settle_start = std::chrono::steady_clock::now();
    PreparedPacking prepared = prepare_packing(s, progress);
    const std::string particles_initial = particles_csv(prepared.world.discs);
    RunTiming timing;
    timing.threads = options.threads;
    timing.settle_wall_time_s = seconds_since(settle_start);

    std::unique_ptr<Engine> engine = make_engine(options.engine, s, std::move(prepared.world));
    TimeseriesRecorder timeseries(engine->world());
    const auto steps = static_cast<std::int64_t>(std::llround(s.run.duration_s / s.run.dt_s));
    const auto sample_every = std::max<std::int64_t>(1, std::llround(s.run.output_every_s / s.run.dt_s));
    const auto run_start = std::chrono::steady_clock::now();
    SnapshotRecorder snapshots(s.run.snapshots_s);
    timeseries.sample(engine->world());
    snapshots.observe(engine->world(), s.run.dt_s);
    for (std::int64_t k = 1; k <= steps; ++k) {
        engine->step();
        if (k % sample_every == 0 || k == steps) timeseries.sample(engine->world());
        snapshots.observe(engine->world(), s.run.dt_s);
        progress.update("run", engine->world().time_s, s.run.duration_s, k, engine->world());
    }
    timing.wall_time_s = seconds_since(run_start);

    const nlohmann::json summary = summary_json(s, *engine, prepared.report, timeseries, timing);
    std::filesystem::create_directories(options.out_dir);
    const auto& out = options.out_dir;
    if (!options.resolved_scenario_toml.empty()) write_file_atomically(out / "scenario.toml", options.resolved_scenario_toml);
    write_file_atomically(out / "particles_initial.csv", particles_initial);
    write_file_atomically(out / "particles_final.csv", particles_csv(engine->world().discs));
    write_file_atomically(out / "bonds_final.csv", bonds_csv(engine->world().bonds));
    write_file_atomically(out / "timeseries.csv", timeseries.csv());
    snapshots.write(out);
    write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
    progress.message("run: " + std::to_string(steps) + " steps in " + std::to_string(timing.wall_time_s) + " s, " +
                     std::to_string(static_cast<long long>(summary["particle_steps_per_second"].get<double>())) +
                     " particle-steps/s; results in " + out.string());
    return summary;
}

}  // namespace soilbin
