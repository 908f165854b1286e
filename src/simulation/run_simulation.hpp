#pragma once
// One run from a validated scenario to a results folder:
// scenario -> prepared packing -> engine stepping the World -> observers -> files.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "engines/engine.hpp"
#include "observers/progress.hpp"
#include "observers/timeseries_csv.hpp"
#include "scenario/scenario.hpp"
#include "simulation/prepare_packing.hpp"

namespace soilbin {

struct RunOptions {
    std::string engine = "reference";
    std::filesystem::path out_dir;  // created if missing; files inside are replaced whole
    int threads = 1;
    bool show_progress = true;
    std::string resolved_scenario_toml;  // saved as scenario.toml beside the results (may be empty)
    // A bed shared between runs (shared_bed.hpp): read from this file where
    // it exists, else prepared and saved there. Empty: the run prepares its own.
    std::filesystem::path shared_bed_file;
    std::string bed_key;  // the scenario's bed_key(), with a shared bed
    // Go on from out_dir/checkpoint.bin (run.checkpoint_every_s), which must
    // be of this scenario (resolved_scenario_toml) and engine, instead of
    // preparing a bed.
    bool resume = false;
};

// The bed a run starts from: the shared bed where options name one that
// exists, else prepared (and saved as the shared bed where one is named).
// `settle_wall_time_s`: what preparing it took, when it was made.
PreparedPacking prepared_bed(const Scenario& scenario, const RunOptions& options, Progress& progress,
                             double& settle_wall_time_s);

// A lab test (scenario.lab) runs as lab/run_lab.hpp says instead.
// Runs the scenario (or resumes it: options.resume) and writes summary.json, timeseries.csv,
// particles_initial.csv, particles_final.csv, bonds_final.csv and snapshots/
// to out_dir. Returns the summary. (The pictures are drawn from these files
// afterwards: pictures::render_results.)
nlohmann::json run_simulation(const Scenario& scenario, const RunOptions& options);

// A finished run on one engine: its summary, its timeseries and the engine
// with the final World.
struct EngineRun {
    nlohmann::json summary;
    TimeseriesRecorder timeseries;
    std::unique_ptr<Engine> engine;
};

// Runs `engine` (holding a prepared bed) for run.duration_s and writes the
// results to options.out_dir; with run.checkpoint_every_s, checkpoint.bin
// there as it goes (removed once the results are whole).
EngineRun run_prepared(const Scenario& scenario, std::unique_ptr<Engine> engine, const PackingReport& packing,
                       double settle_wall_time_s, const RunOptions& options, Progress& progress);

}  // namespace soilbin
