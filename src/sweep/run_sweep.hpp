#pragma once
// Running a sweep's points and collecting their tables, in one results
// folder:
//   sweep_plan.json        what sweep this folder holds (a different one is refused)
//   points/<id>/           each point's ordinary run folder, complete
//   points/<id>.partial/   a point being run (a complete one is renamed into place)
//   logs/<id>.log          what the point's run printed
//   beds/<key>.bed         the settled beds the points share (simulation/shared_bed.hpp)
//   sweep.csv, sweep_summary.csv, sweep.json   the tables (sweep_tables.hpp)
//   plots/, montage.png    what to look at (sweep_pictures.hpp)
// A point whose folder holds a summary.json is done and not run again, so a
// sweep killed at any moment finishes with the same command.
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep/sweep_plan.hpp"
#include "sweep/sweep_tables.hpp"

namespace soilbin::sweep {

struct SweepOptions {
    std::filesystem::path out_dir;
    std::string engine = "reference";
    int jobs = 1;     // points run at once, each in a process of its own
    int threads = 1;  // per point
    bool quiet = false;
    bool pictures = true;                    // plots/ and montage.png (sweep_pictures.hpp) with the tables
    std::string command_line;                // for sweep.json
    std::vector<std::string> point_command;  // argv of this sweep for one point: `--point I` is appended
};

// A JSON file a sweep wrote (a point's summary.json, the plan); none where
// it is missing or is not JSON.
std::optional<nlohmann::json> read_json(const std::filesystem::path& file);

// Checks the folder holds this sweep or none, and claims it (sweep_plan.json).
// Throws std::invalid_argument where it holds another sweep or something else
// (or, where `must_hold_it`, where it holds no sweep: nothing to collect).
void claim_out_dir(const Plan& plan, const SweepOptions& options, bool must_hold_it = false);

// Runs point `index` in this process into points/<id>/; a point already
// done is left as it is. Returns false where it was already done.
bool run_point(const Plan& plan, std::size_t index, const SweepOptions& options);

// Runs every point not yet done, `jobs` at a time (each point a child
// `point_command --point I`), printing progress; then collects. Returns the
// number of points that failed (their logs are named on stderr).
std::size_t run_sweep(const Plan& plan, const SweepOptions& options);

// One line on stderr as each point ends: which, how long, about how long is left.
class SweepProgress {
public:
    SweepProgress(const Plan& plan, const SweepOptions& options, std::size_t to_run);
    void finished(std::size_t index, bool ok, double point_wall_s, std::size_t left);

private:
    const Plan& plan_;
    bool quiet_;
    std::size_t to_run_, finished_ = 0;
    std::chrono::steady_clock::time_point start_;
};

// Names each failed point's log on stderr.
void report_failures(const Plan& plan, const SweepOptions& options, const std::vector<std::size_t>& failed);

// The tables of the points done so far, and their plots and montage, written into the folder.
SweepTables collect_sweep(const Plan& plan, const SweepOptions& options);

}  // namespace soilbin::sweep
