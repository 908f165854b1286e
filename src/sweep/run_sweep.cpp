#include "sweep/run_sweep.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "observers/atomic_file.hpp"
#include "observers/wall_clock.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/run_simulation.hpp"
#include "sweep/point_queue.hpp"
#include "sweep/sweep_folder.hpp"
#include "sweep/sweep_pictures.hpp"

namespace soilbin::sweep {

namespace fs = std::filesystem;

std::optional<nlohmann::json> read_json(const fs::path& file) {
    std::ifstream in(file);
    if (!in) return std::nullopt;
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
        return std::nullopt;  // never written half (atomic_file.hpp); a foreign file counts as not done
    }
}

namespace {

nlohmann::json plan_record(const Plan& plan, const SweepOptions& options) {
    nlohmann::json record = plan.identity();
    record["engine"] = options.engine;
    return record;
}

// Starts `argv` with its output into `log`; the child dies with this process
// (a killed sweep leaves no point running, so its rerun owns every folder).
pid_t start_child(const std::vector<std::string>& argv, const fs::path& log) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const std::string log_name = log.string();
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("sweep: cannot start a point's process");
    if (pid == 0) {
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(127);  // the sweep died before the line above
        const int fd = open(log_name.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, STDOUT_FILENO);
            dup2(fd, STDERR_FILENO);
            close(fd);
        }
        execv("/proc/self/exe", args.data());
        _exit(127);
    }
    return pid;
}

}  // namespace

void claim_out_dir(const Plan& plan, const SweepOptions& options, bool must_hold_it) {
    const fs::path record_file = options.out_dir / "sweep_plan.json";
    const nlohmann::json record = plan_record(plan, options);
    if (fs::exists(record_file)) {
        const std::optional<nlohmann::json> held = read_json(record_file);
        if (!held || *held != record)
            throw std::invalid_argument("--out " + options.out_dir.string() +
                                        " holds a different sweep (its sweep_plan.json): choose another folder, or "
                                        "delete it to start again");
        return;
    }
    if (must_hold_it)
        throw std::invalid_argument("--out " + options.out_dir.string() + " holds no sweep (no sweep_plan.json)");
    if (fs::exists(options.out_dir) && !fs::is_empty(options.out_dir))
        throw std::invalid_argument("--out " + options.out_dir.string() +
                                    " is not empty and holds no sweep: choose another folder");
    fs::create_directories(options.out_dir);
    write_file_atomically(record_file, record.dump(2) + "\n");
}

bool run_point(const Plan& plan, std::size_t index, const SweepOptions& options) {
    if (index >= plan.points.size())
        throw std::invalid_argument("--point " + std::to_string(index) + ": the sweep has " +
                                    std::to_string(plan.points.size()) + " points (0 to " +
                                    std::to_string(plan.points.size() - 1) + ")");
    const Point& p = plan.points[index];
    if (point_done(options.out_dir, p)) return false;
    const fs::path done = point_dir(options.out_dir, p), partial = fs::path(done.string() + ".partial");
    // A point killed after a checkpoint (run.checkpoint_every_s) goes on from it; any other unfinished one starts
    // again.
    const bool resume = fs::exists(partial / "checkpoint.bin");
    if (!resume) fs::remove_all(partial);
    fs::remove_all(done);  // a folder without its summary.json was not finished
    const std::vector<std::string> overrides = plan.overrides(p);
    const std::string scenario = plan.request.scenario.string();
    RunOptions run;
    run.engine = options.engine;
    run.out_dir = partial;
    run.threads = options.threads;
    run.show_progress = !options.quiet;
    run.resolved_scenario_toml = resolved_scenario_text(scenario, overrides);
    run.bed_key = point_bed_key(plan, p);
    run.shared_bed_file = bed_file(options.out_dir, run.bed_key);
    run.resume = resume;
    run_simulation(load_scenario(scenario, overrides), run);
    fs::rename(partial, done);
    return true;
}

SweepTables collect_sweep(const Plan& plan, const SweepOptions& options) {
    std::vector<std::optional<nlohmann::json>> summaries(plan.points.size());
    for (const Point& p : plan.points) summaries[p.index] = read_json(point_dir(options.out_dir, p) / "summary.json");
    SweepTables tables = sweep_tables(plan, summaries, options.command_line);
    write_file_atomically(options.out_dir / "sweep.csv", tables.runs_csv);
    write_file_atomically(options.out_dir / "sweep_summary.csv", tables.summary_csv);
    write_file_atomically(options.out_dir / "sweep.json", tables.json.dump(2) + "\n");
    if (options.pictures) {
        write_sweep_plots(plan, tables.json, options.out_dir);
        write_sweep_montage(plan, options.out_dir);
    }
    return tables;
}

std::size_t run_sweep(const Plan& plan, const SweepOptions& options) {
    fs::create_directories(options.out_dir / "points");
    fs::create_directories(options.out_dir / "logs");
    PointQueue queue(plan, options);
    if (!options.quiet)
        std::fprintf(stderr,
                     "sweep: %zu points (%zu grid points x %zu seeds), %zu done before, %zu to run, %d at a time\n",
                     plan.points.size(), plan.grid_points, plan.axes.back().values.size(), queue.done_before(),
                     queue.waiting(), options.jobs);
    SweepProgress progress(plan, options, queue.waiting());
    std::map<pid_t, std::pair<std::size_t, std::chrono::steady_clock::time_point>> running;
    std::vector<std::size_t> failed;
    while (!queue.empty() || !running.empty()) {
        while (running.size() < static_cast<std::size_t>(options.jobs)) {
            const std::optional<std::size_t> index = queue.next();
            if (!index) break;  // the rest wait for a bed being settled, or none is left
            std::vector<std::string> argv = options.point_command;
            argv.insert(argv.end(), {"--point", std::to_string(*index), "--threads", std::to_string(options.threads)});
            running[start_child(argv, point_log(options.out_dir, plan.points[*index]))] = {
                *index, std::chrono::steady_clock::now()};
        }
        int status = 0;
        const pid_t pid = waitpid(-1, &status, 0);
        if (pid < 0) throw std::runtime_error("sweep: lost track of the points' processes");
        const auto it = running.find(pid);
        if (it == running.end()) continue;
        const auto [index, began] = it->second;
        running.erase(it);
        queue.finished(index);
        const bool ok =
            WIFEXITED(status) && WEXITSTATUS(status) == 0 && point_done(options.out_dir, plan.points[index]);
        if (!ok) failed.push_back(index);
        progress.finished(index, ok, seconds_since(began), queue.waiting() + running.size());
    }
    report_failures(plan, options, failed);
    collect_sweep(plan, options);
    return failed.size();
}

SweepProgress::SweepProgress(const Plan& plan, const SweepOptions& options, std::size_t to_run)
    : plan_(plan), quiet_(options.quiet), to_run_(to_run), start_(std::chrono::steady_clock::now()) {}

void SweepProgress::finished(std::size_t index, bool ok, double point_wall_s, std::size_t left) {
    ++finished_;
    if (quiet_) return;
    const Point& p = plan_.points[index];
    const double elapsed_s = seconds_since(start_);
    const double left_s = elapsed_s / static_cast<double>(finished_) * static_cast<double>(left);
    std::fprintf(stderr, "sweep: %zu/%zu %s point %s (%s) in %.0f s; about %.0f s left\n", finished_, to_run_,
                 ok ? "done:" : "FAILED:", p.id.c_str(), p.settings_text().c_str(), point_wall_s, left_s);
}

void report_failures(const Plan& plan, const SweepOptions& options, const std::vector<std::size_t>& failed) {
    for (const std::size_t index : failed)
        std::fprintf(stderr, "sweep: point %s failed; its output is in %s\n", plan.points[index].id.c_str(),
                     point_log(options.out_dir, plan.points[index]).string().c_str());
}

}  // namespace soilbin::sweep
