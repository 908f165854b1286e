// `make bench`: particle-steps per second of each engine on the paper's
// two-curved-shanks bed while the shanks vibrate. Never part of `make test`.
// The bed is prepared once (settling takes ~20 s); each benchmark then steps
// a fresh copy of it from t = 0 (the shanks start moving at once).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>

#include <omp.h>
#include <sched.h>

#include "engines/engine.hpp"
#include "observers/progress.hpp"
#include "scenario/derived.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/prepare_packing.hpp"

#include "summary_reporter.hpp"

using namespace soilbin;

namespace {

struct Bed {
    Scenario scenario;
    World world;
};

// Each scenario's bed is prepared once per process (not timed).
const Bed& bed(const std::string& scenario_path) {
    static std::map<std::string, Bed> beds;
    auto found = beds.find(scenario_path);
    if (found == beds.end()) {
        Bed b;
        b.scenario = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/" + scenario_path);
        Progress quiet(false);
        b.world = prepare_packing(b.scenario, quiet).world;
        found = beds.emplace(scenario_path, std::move(b)).first;
    }
    return found->second;
}

// Holds the calling thread on one CPU, the first the process may use, while
// it lives. This machine's two CPUs run at different speeds (by up to 30%,
// changing from minute to minute): a one-thread run the scheduler moves
// between them mixes the two, and two scaling bins landing on different
// ones give a cost ratio that says nothing of the kernel (docs/performance.md).
class PinnedToOneCpu {
public:
    PinnedToOneCpu() {
        if (sched_getaffinity(0, sizeof(saved_), &saved_) != 0) return;
        for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
            if (!CPU_ISSET(cpu, &saved_)) continue;
            cpu_set_t one;
            CPU_ZERO(&one);
            CPU_SET(cpu, &one);
            pinned_ = sched_setaffinity(0, sizeof(one), &one) == 0;
            return;
        }
    }
    ~PinnedToOneCpu() {
        if (pinned_) sched_setaffinity(0, sizeof(saved_), &saved_);
    }
    PinnedToOneCpu(const PinnedToOneCpu&) = delete;
    PinnedToOneCpu& operator=(const PinnedToOneCpu&) = delete;

private:
    cpu_set_t saved_{};
    bool pinned_ = false;
};

// Steps a fresh copy of the bed from t = 0 (the shanks start moving at once):
// enough steps per iteration to cover neighbour-list rebuilds and the first
// bond failures, few enough for Box2D to finish in seconds.
void run_engine(benchmark::State& state, const std::string& scenario_path, const char* engine_name, int steps,
                int threads) {
    const Bed& b = bed(scenario_path);
    omp_set_num_threads(threads);
    // One thread runs on one CPU; two threads keep both (their team was made
    // unpinned, before any one-thread run, when the beds were prepared).
    std::optional<PinnedToOneCpu> pinned;
    if (threads == 1) pinned.emplace();
    // As a run does (run_simulation.cpp): the discs' loads kept only on the steps the time series samples.
    const std::int64_t sample_every = steps_per_sample(b.scenario);
    std::int64_t particle_steps = 0;
    for (auto _ : state) {
        state.PauseTiming();
        std::unique_ptr<Engine> engine = make_engine(engine_name, b.scenario, b.world);
        state.ResumeTiming();
        for (int k = 1; k <= steps; ++k) {
            engine->keep_disc_loads(k % sample_every == 0);
            engine->step();
        }
        particle_steps += static_cast<std::int64_t>(engine->world().discs.size()) * steps;
    }
    omp_set_num_threads(1);
    state.counters["particle_steps_per_s"] =
        benchmark::Counter(static_cast<double>(particle_steps), benchmark::Counter::kIsRate);
    // Wall time per disc and step, ns: flat across the scaling series if the cost is linear in N.
    state.counters["ns_per_particle_step"] = benchmark::Counter(
        static_cast<double>(particle_steps) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["discs"] = static_cast<double>(b.world.discs.size());
    state.counters["threads"] = threads;
}

const char* const kPaper = "scenarios/paper/two-curved-shanks.toml";

void BM_reference_paper(benchmark::State& state) {
    run_engine(state, kPaper, "reference", 1000, static_cast<int>(state.range(0)));
}
void BM_box2d_paper(benchmark::State& state) {
    run_engine(state, kPaper, "box2d", 200, static_cast<int>(state.range(0)));
}
void BM_reference_scaling(benchmark::State& state) {
    static const char* const series[] = {"scenarios/scaling/13k.toml", "scenarios/scaling/52k.toml",
                                         "scenarios/scaling/210k.toml"};
    run_engine(state, series[state.range(0)], "reference", 200, 1);
}

// Besides the mean, median and spread: the fastest repetition (the smallest
// time and ns per particle-step; for the rate counter it is the slowest). The
// machine's slow minutes only ever add time, so the scaling series' cost
// ratio is also given from each bin's fastest repetition.
double smallest(const std::vector<double>& values) { return *std::min_element(values.begin(), values.end()); }

}  // namespace

BENCHMARK(BM_reference_paper)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK(BM_box2d_paper)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
// Arg: 0, 1, 2 for the 13k, 52k and 210k bins (scenarios/scaling/).
BENCHMARK(BM_reference_scaling)
    ->ArgName("bin")
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0)
    ->ComputeStatistics("min", smallest);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    soilbin::bench::SummaryReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    return 0;
}
