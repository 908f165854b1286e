#include "simulation/run_simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include <omp.h>

#include "checkpoint/byte_archive.hpp"
#include "checkpoint/run_checkpoint.hpp"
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

namespace {

constexpr const char* kCheckpointFile = "checkpoint.bin";

// What a run keeps beside the engine: the recorders, and what is measured
// from t = 0 (the World then, where checkpoints are written).
struct RunRecorders {
    RunRecorders(const Scenario& s, const World& start, const fs::path& out_dir, bool keeps_start)
        : particles_initial(particles_csv(start.discs)),
          bed_at_bonding(metrics::disc_positions(start.discs)),
          fabric_at_bonding(metrics::intact_bond_fabric(start)),  // t = 0: every bond
          timeseries(start),
          snapshots(s.run.snapshots_s),
          frames(s, start),
          guard(s, start),
          vtk(s, start, out_dir) {
        if (keeps_start) this->start = start;
    }
    void observe(const World& w, double dt_s) {
        snapshots.observe(w, dt_s);
        frames.observe(w, dt_s);
        vtk.observe(w, dt_s);
    }
    std::string save() const {
        ByteWriter out;
        timeseries.save(out);
        snapshots.save(out);
        frames.save(out);
        vtk.save(out);
        return out.take();
    }
    void restore(const std::string& bytes, const std::string& source) {
        ByteReader in(bytes, source);
        timeseries.restore(in);
        snapshots.restore(in);
        frames.restore(in);
        vtk.restore(in);
        if (!in.at_end()) throw std::invalid_argument(source + ": the recorders' state does not read");
    }

    std::string particles_initial;
    pictures::DiscPositions bed_at_bonding;
    metrics::Fabric fabric_at_bonding;
    TimeseriesRecorder timeseries;
    SnapshotRecorder snapshots;
    FramesRecorder frames;
    EnergyGuard guard;
    VtkRecorder vtk;
    std::optional<World> start;
};

// Steps between checkpoints, 0 for none.
std::int64_t steps_per_checkpoint(const Scenario& s) {
    if (!(s.run.checkpoint_every_s > 0.0)) return 0;
    return std::max<std::int64_t>(1, std::llround(s.run.checkpoint_every_s / s.run.dt_s));
}

// Before minutes of settling: an engine that cannot checkpoint, or a lab test, refuses the key.
void check_checkpoints_possible(const Scenario& s, const Engine& engine) {
    if (steps_per_checkpoint(s) == 0) return;
    if (s.lab.kind != LabKind::none)
        throw std::invalid_argument("run.checkpoint_every_s: a lab test is not checkpointed; set it to 0");
    if (!engine.contact_history())
        throw std::invalid_argument("run.checkpoint_every_s: the " + std::string(engine.name()) +
                                    " engine cannot write checkpoints (Box2D keeps state of its own that it cannot "
                                    "hand over); run on the reference engine, or set it to 0");
}

void write_run_checkpoint(const Engine& engine, const RunRecorders& rec, std::int64_t steps_done,
                          const PackingReport& packing, double settle_wall_time_s, const RunOptions& options,
                          Progress& progress) {
    const auto began = std::chrono::steady_clock::now();
    RunCheckpoint c;
    c.header.scenario_toml = options.resolved_scenario_toml;
    c.header.engine = std::string(engine.name());
    c.steps_done = steps_done;
    c.packing = packing;
    c.settle_wall_time_s = settle_wall_time_s;
    c.start = *rec.start;
    c.now = engine.world();
    c.contacts = *engine.contact_history();
    c.recorders = rec.save();
    fs::create_directories(options.out_dir);
    const fs::path file = options.out_dir / kCheckpointFile;
    write_checkpoint(file, c);
    char line[256];
    std::snprintf(line, sizeof line, "checkpoint at t = %.4g s: %.3g MB in %.3g s (%s)", c.now.time_s,
                  static_cast<double>(fs::file_size(file)) / 1e6, seconds_since(began), file.string().c_str());
    progress.message(line);
}

// The run's steps from steps_done + 1 on, then its results.
EngineRun run_steps_from(const Scenario& s, std::unique_ptr<Engine> engine, RunRecorders& rec, std::int64_t steps_done,
                         const PackingReport& packing, double settle_wall_time_s, const RunOptions& options,
                         Progress& progress) {
    RunTiming timing;
    timing.threads = options.threads;
    timing.settle_wall_time_s = settle_wall_time_s;
    timing.steps_before = steps_done;
    const std::int64_t steps = run_steps(s), sample_every = steps_per_sample(s);
    const std::int64_t checkpoint_every = steps_per_checkpoint(s);
    const std::string phase = "run " + std::string(engine->name());
    const auto run_start = std::chrono::steady_clock::now();
    if (steps_done == 0) {
        rec.timeseries.sample(engine->world());
        rec.observe(engine->world(), s.run.dt_s);
    }
    for (std::int64_t k = steps_done + 1; k <= steps; ++k) {
        const bool sampled = k % sample_every == 0 || k == steps;
        engine->keep_disc_loads(sampled);  // the time series reads the discs' loads, nothing else does
        engine->step();
        if (sampled) {
            rec.timeseries.sample(engine->world());
            rec.guard.check(engine->world(), rec.timeseries.last_kinetic_energy_J());
        }
        rec.observe(engine->world(), s.run.dt_s);
        if (checkpoint_every > 0 && k % checkpoint_every == 0 && k < steps)
            write_run_checkpoint(*engine, rec, k, packing, settle_wall_time_s, options, progress);
        progress.update(phase, engine->world().time_s, s.run.duration_s, k, engine->world());
    }
    timing.wall_time_s = seconds_since(run_start);

    EngineRun run{nlohmann::json{}, std::move(rec.timeseries), nullptr};
    run.summary = summary_json(s, *engine, packing, run.timeseries, timing, rec.fabric_at_bonding);
    run.summary["metrics"] = metrics::failure_metrics(metrics::metrics_input(s, rec.bed_at_bonding, engine->world()));
    std::filesystem::create_directories(options.out_dir);
    const auto& out = options.out_dir;
    if (!options.resolved_scenario_toml.empty())
        write_file_atomically(out / "scenario.toml", options.resolved_scenario_toml);
    write_file_atomically(out / "particles_initial.csv", rec.particles_initial);
    write_file_atomically(out / "particles_final.csv", particles_csv(engine->world().discs));
    write_file_atomically(out / "bonds_final.csv", bonds_csv(engine->world().bonds));
    write_file_atomically(out / "timeseries.csv", run.timeseries.csv());
    rec.snapshots.write(out);
    rec.frames.write(out);
    rec.vtk.finish();
    write_file_atomically(out / "summary.json", run.summary.dump(2) + "\n");
    fs::remove(out / kCheckpointFile);  // the run is whole: nothing to resume
    progress.message(phase + ": " + std::to_string(steps - steps_done) + " steps in " +
                     std::to_string(timing.wall_time_s) + " s, " +
                     std::to_string(static_cast<long long>(run.summary["particle_steps_per_second"].get<double>())) +
                     " particle-steps/s; results in " + out.string());
    run.engine = std::move(engine);
    return run;
}

// The run from out_dir's checkpoint, which must be of this scenario and engine.
EngineRun resume_run(const Scenario& s, const RunOptions& options, Progress& progress) {
    const fs::path file = options.out_dir / kCheckpointFile;
    const CheckpointHeader header = read_checkpoint_header(file);
    if (scenario_fingerprint(header.scenario_toml) != scenario_fingerprint(options.resolved_scenario_toml))
        throw std::invalid_argument(file.string() +
                                    ": a checkpoint of another scenario (or other --set values): it "
                                    "holds\n" +
                                    header.scenario_toml);
    if (header.engine != options.engine)
        throw std::invalid_argument(file.string() + ": written by the " + header.engine + " engine, not the " +
                                    options.engine + " (--engine " + header.engine + ")");
    RunCheckpoint c = read_checkpoint(file, s);
    std::unique_ptr<Engine> engine = make_engine(header.engine, s, std::move(c.now));
    engine->restore_contact_history(c.contacts);
    RunRecorders rec(s, c.start, options.out_dir, true);
    rec.restore(c.recorders, file.string());
    progress.message("resumed from " + file.string() + " at t = " + std::to_string(engine->world().time_s) +
                     " s (step " + std::to_string(c.steps_done) + " of " + std::to_string(run_steps(s)) + ")");
    return run_steps_from(s, std::move(engine), rec, c.steps_done, c.packing, c.settle_wall_time_s, options, progress);
}

}  // namespace

nlohmann::json run_simulation(const Scenario& s, const RunOptions& options) {
    omp_set_num_threads(options.threads);
    Progress progress(options.show_progress);
    // Refuse an unknown engine, or checkpoints it cannot write, before minutes of settling, with an empty world.
    check_checkpoints_possible(s, *make_engine(options.engine, s, World{}));
    if (options.resume) {
        if (s.lab.kind != LabKind::none) throw std::invalid_argument("--resume: a lab test is not checkpointed");
        return resume_run(s, options, progress).summary;
    }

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
    check_checkpoints_possible(s, *engine);
    RunRecorders rec(s, engine->world(), options.out_dir, steps_per_checkpoint(s) > 0);
    return run_steps_from(s, std::move(engine), rec, 0, packing, settle_wall_time_s, options, progress);
}

}  // namespace soilbin
