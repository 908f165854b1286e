#include "sweep/mpi_sweep.hpp"

#include <fcntl.h>
#include <mpi.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "observers/wall_clock.hpp"
#include "sweep/point_queue.hpp"
#include "sweep/sweep_folder.hpp"

namespace soilbin::sweep {

namespace {

constexpr int kReady = 1, kWork = 2;
constexpr std::int64_t kStop = -1, kNothingYet = -1;

// Runs one point in this process with its output in the point's log, as a
// child of --jobs would write it; false where the run failed.
bool run_point_logged(const Plan& plan, std::size_t index, const SweepOptions& options) {
    std::fflush(stdout);
    std::fflush(stderr);
    const int log = open(point_log(options.out_dir, plan.points[index]).c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int saved_out = dup(STDOUT_FILENO), saved_err = dup(STDERR_FILENO);
    if (log >= 0) dup2(log, STDOUT_FILENO), dup2(log, STDERR_FILENO), close(log);
    bool ok = true;
    try {
        run_point(plan, index, options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "soilbin: %s\n", e.what());
        ok = false;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    dup2(saved_out, STDOUT_FILENO), dup2(saved_err, STDERR_FILENO);
    close(saved_out), close(saved_err);
    return ok && point_done(options.out_dir, plan.points[index]);
}

// Rank 0: hands each rank that asks the next point that may start; a rank
// asking while every point left waits for a bed being settled waits too.
std::size_t deal(const Plan& plan, const SweepOptions& options, int ranks) {
    PointQueue queue(plan, options);
    if (!options.quiet)
        std::fprintf(stderr, "sweep: %zu points, %zu done before, %zu to run on %d MPI worker ranks (rank 0 deals)\n",
                     plan.points.size(), queue.done_before(), queue.waiting(), ranks - 1);
    SweepProgress progress(plan, options, queue.waiting());
    std::vector<std::size_t> failed;
    std::vector<int> idle;
    std::vector<std::chrono::steady_clock::time_point> began(plan.points.size());
    int working = 0, stopped = 0;
    const auto give = [&](int rank) {
        const std::optional<std::size_t> index = queue.next();
        if (index) {
            const std::int64_t message = static_cast<std::int64_t>(*index);
            began[*index] = std::chrono::steady_clock::now();
            MPI_Send(&message, 1, MPI_INT64_T, rank, kWork, MPI_COMM_WORLD);
            ++working;
        } else if (!queue.empty()) {
            idle.push_back(rank);  // a bed it needs is being settled
        } else {
            MPI_Send(&kStop, 1, MPI_INT64_T, rank, kWork, MPI_COMM_WORLD);
            ++stopped;
        }
    };
    while (stopped < ranks - 1) {
        std::int64_t report[2];  // the point it ran (or kNothingYet), and 1 where it ran well
        MPI_Status status;
        MPI_Recv(report, 2, MPI_INT64_T, MPI_ANY_SOURCE, kReady, MPI_COMM_WORLD, &status);
        if (report[0] != kNothingYet) {
            const auto index = static_cast<std::size_t>(report[0]);
            --working;
            queue.finished(index);
            if (report[1] != 1) failed.push_back(index);
            progress.finished(index, report[1] == 1, seconds_since(began[index]),
                              queue.waiting() + static_cast<std::size_t>(working));
            std::vector<int> waiting_ranks;
            waiting_ranks.swap(idle);
            for (const int rank : waiting_ranks) give(rank);
        }
        give(status.MPI_SOURCE);
    }
    report_failures(plan, options, failed);
    collect_sweep(plan, options);
    return failed.size();
}

void work(const Plan& plan, const SweepOptions& options) {
    std::int64_t report[2] = {kNothingYet, 0};
    for (;;) {
        MPI_Send(report, 2, MPI_INT64_T, 0, kReady, MPI_COMM_WORLD);
        std::int64_t index = kStop;
        MPI_Recv(&index, 1, MPI_INT64_T, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (index == kStop) return;
        report[0] = index;
        report[1] = run_point_logged(plan, static_cast<std::size_t>(index), options) ? 1 : 0;
    }
}

}  // namespace

std::size_t run_sweep_mpi(const Plan& plan, const SweepOptions& options, bool& is_rank_0) {
    MPI_Init(nullptr, nullptr);
    int rank = 0, ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    is_rank_0 = rank == 0;
    // Rank 0 alone claims the folder; a refusal ends every rank.
    int claimed = 1;
    std::string refusal;
    if (rank == 0) try {
            claim_out_dir(plan, options);
        } catch (const std::invalid_argument& e) {
            refusal = e.what();
            claimed = 0;
        }
    MPI_Bcast(&claimed, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (!claimed) {
        MPI_Finalize();
        if (rank == 0) throw std::invalid_argument(refusal);
        return 0;
    }
    std::size_t failed = 0;
    if (ranks == 1) {  // nobody to deal to: the one rank runs the points itself
        std::filesystem::create_directories(options.out_dir / "logs");
        PointQueue queue(plan, options);
        std::vector<std::size_t> failed_points;
        SweepProgress progress(plan, options, queue.waiting());
        while (const std::optional<std::size_t> index = queue.next()) {
            const auto began = std::chrono::steady_clock::now();
            const bool ok = run_point_logged(plan, *index, options);
            queue.finished(*index);
            if (!ok) failed_points.push_back(*index);
            progress.finished(*index, ok, seconds_since(began), queue.waiting());
        }
        report_failures(plan, options, failed_points);
        collect_sweep(plan, options);
        failed = failed_points.size();
    } else if (rank == 0) {
        std::filesystem::create_directories(options.out_dir / "points");
        std::filesystem::create_directories(options.out_dir / "logs");
        failed = deal(plan, options, ranks);
    } else {
        work(plan, options);
    }
    MPI_Finalize();
    return failed;
}

}  // namespace soilbin::sweep
