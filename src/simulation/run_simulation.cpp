#include "simulation/run_simulation.hpp"

#include <chrono>
#include <cmath>

#include <omp.h>

#include "engines/engine.hpp"
#include "lab/run_lab.hpp"
#include "metrics/bed_fabric.hpp"
#include "metrics/failure_metrics.hpp"
#include "observers/atomic_file.hpp"
#include "observers/final_state_csv.hpp"
#include "observers/frames_file.hpp"
#include "observers/progress.hpp"
#include "observers/snapshots.hpp"
#include "observers/summary_json.hpp"
#include "observers/timeseries_csv.hpp"
#include "observers/vtk_files.hpp"
#include "observers/wall_clock.hpp"
#include "scenario/derived.hpp"
#include "simulation/energy_guard.hpp"
#include "simulation/prepare_packing.hpp"
#include "simulation/shared_bed.hpp"

namespace soilbin {

namespace fs = std::filesystem;

PreparedPacking prepared_bed(const Scenario& s, const RunOptions& options, Progress& progress,
                             double& settle_wall_time_s) {
    const auto settle_start = std::chrono::steady_clock::now();
    PreparedPacking prepared;
    const fs::path& shared = options.shared_bed_file;
    if (!shared.empty() && fs::exists(shared)) {
        SharedBed bed = read_shared_bed(shared, options.bed_key, s);
        prepared = std::move(bed.prepared);
        settle_wall_time_s = bed.settle_wall_time_s;  // the bed's own, so the summary is the run's as if alone
        progress.message("packing: the shared bed " + shared.string() + ", " +
                         std::to_string(prepared.world.discs.size()) + " discs, " +
                         std::to_string(prepared.report.bonds_installed) + " bonds");
    } else {
        prepared = prepare_packing(s, progress);
        settle_wall_time_s = seconds_since(settle_start);
        if (!shared.empty()) write_shared_bed(shared, options.bed_key, prepared, settle_wall_time_s);
    }
    return prepared;
}

nlohmann::json run_simulation(const Scenario& s, const RunOptions& options) {
    omp_set_num_threads(options.threads);
    Progress progress(options.show_progress);
    // Refuse an unknown engine before minutes of settling, with an empty world.
    make_engine(options.engine, s, World{});

    if (s.lab.kind != LabKind::none) return lab::run_lab(s, options, progress);
    double settle_wall_time_s = 0.0;
    PreparedPacking prepared = prepared_bed(s, options, progress, settle_wall_time_s);
    const PackingReport report = prepared.report;
    EngineRun run = run_prepared(s, make_engine(options.engine, s, std::move(prepared.world)), report,
                                 settle_wall_time_s, options, progress);
    return run.summary;
}

EngineRun run_prepared(const Scenario& s, std::unique_ptr<Engine> engine, const PackingReport& packing,
                       double settle_wall_time_s, const RunOptions& options, Progress& progress) {
    const std::string particles_initial = particles_csv(engine->world().discs);
    const pictures::DiscPositions bed_at_bonding = metrics::disc_positions(engine->world().discs);
    const metrics::Fabric fabric_at_bonding = metrics::intact_bond_fabric(engine->world());  // t = 0: every bond
    RunTiming timing;
    timing.threads = options.threads;
    timing.settle_wall_time_s = settle_wall_time_s;

    EngineRun run{nlohmann::json{}, TimeseriesRecorder(engine->world()), nullptr};
    TimeseriesRecorder& timeseries = run.timeseries;
    const std::int64_t steps = run_steps(s), sample_every = steps_per_sample(s);
    const std::string phase = "run " + std::string(engine->name());
    const auto run_start = std::chrono::steady_clock::now();
    SnapshotRecorder snapshots(s.run.snapshots_s);
    timeseries.sample(engine->world());
    snapshots.observe(engine->world(), s.run.dt_s);
    FramesRecorder frames(s, engine->world());
    frames.observe(engine->world(), s.run.dt_s);
    const EnergyGuard guard(s, engine->world());
    VtkRecorder vtk(s, engine->world(), options.out_dir);
    vtk.observe(engine->world(), s.run.dt_s);
    for (std::int64_t k = 1; k <= steps; ++k) {
        const bool sampled = k % sample_every == 0 || k == steps;
        engine->keep_disc_loads(sampled);  // the time series reads the discs' loads, nothing else does
        engine->step();
        if (sampled) {
            timeseries.sample(engine->world());
            guard.check(engine->world(), timeseries.last_kinetic_energy_J());
        }
        snapshots.observe(engine->world(), s.run.dt_s);
        frames.observe(engine->world(), s.run.dt_s);
        vtk.observe(engine->world(), s.run.dt_s);
        progress.update(phase, engine->world().time_s, s.run.duration_s, k, engine->world());
    }
    timing.wall_time_s = seconds_since(run_start);

    run.summary = summary_json(s, *engine, packing, timeseries, timing, fabric_at_bonding);
    run.summary["metrics"] = metrics::failure_metrics(metrics::metrics_input(s, bed_at_bonding, engine->world()));
    std::filesystem::create_directories(options.out_dir);
    const auto& out = options.out_dir;
    if (!options.resolved_scenario_toml.empty())
        write_file_atomically(out / "scenario.toml", options.resolved_scenario_toml);
    write_file_atomically(out / "particles_initial.csv", particles_initial);
    write_file_atomically(out / "particles_final.csv", particles_csv(engine->world().discs));
    write_file_atomically(out / "bonds_final.csv", bonds_csv(engine->world().bonds));
    write_file_atomically(out / "timeseries.csv", timeseries.csv());
    snapshots.write(out);
    frames.write(out);
    vtk.finish();
    write_file_atomically(out / "summary.json", run.summary.dump(2) + "\n");
    progress.message(phase + ": " + std::to_string(steps) + " steps in " + std::to_string(timing.wall_time_s) + " s, " +
                     std::to_string(static_cast<long long>(run.summary["particle_steps_per_second"].get<double>())) +
                     " particle-steps/s; results in " + out.string());
    run.engine = std::move(engine);
    return run;
}

}  // namespace soilbin
