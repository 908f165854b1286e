// `make bench`: particle-steps per second of each engine on the paper's
// two-curved-shanks bed while the shanks vibrate. Never part of `make test`.
// The bed is prepared once (settling takes ~20 s); each benchmark then steps
// a fresh copy of it from t = 0 (the shanks start moving at once).
#include <benchmark/benchmark.h>

#include <memory>

#include "engines/engine.hpp"
#include "observers/progress.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/prepare_packing.hpp"

using namespace soilbin;

namespace {

struct PaperBed {
    Scenario scenario;
    World world;
};

const PaperBed& paper_bed() {
    static const PaperBed bed = [] {
        PaperBed b;
        b.scenario = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/paper/two-curved-shanks.toml");
        Progress quiet(false);
        b.world = prepare_packing(b.scenario, quiet).world;
        return b;
    }();
    return bed;
}

// Steps per iteration: enough to cover neighbour-list rebuilds and a few
// bond failures, few enough for Box2D to finish in seconds.
void run_engine(benchmark::State& state, const char* engine_name, int steps) {
    const PaperBed& bed = paper_bed();
    std::int64_t particle_steps = 0;
    for (auto _ : state) {
        state.PauseTiming();
        std::unique_ptr<Engine> engine = make_engine(engine_name, bed.scenario, bed.world);
        state.ResumeTiming();
        for (int k = 0; k < steps; ++k) engine->step();
        particle_steps += static_cast<std::int64_t>(engine->world().discs.size()) * steps;
    }
    state.counters["particle_steps_per_s"] =
        benchmark::Counter(static_cast<double>(particle_steps), benchmark::Counter::kIsRate);
    state.counters["discs"] = static_cast<double>(bed.world.discs.size());
}

void BM_reference_paper(benchmark::State& state) { run_engine(state, "reference", 1000); }
void BM_box2d_paper(benchmark::State& state) { run_engine(state, "box2d", 50); }

}  // namespace

BENCHMARK(BM_reference_paper)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_box2d_paper)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

BENCHMARK_MAIN();
