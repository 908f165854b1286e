// soilbin_step_hash: a kernel change's speed and bits in one line, for side-by-side runs.
//
//   build/soilbin_step_hash SCENARIO STEPS THREADS [BED_FILE]
//
// Steps the reference engine STEPS times on THREADS threads from the
// scenario's settled bed (keeping the discs' loads only on the steps a run's
// time series samples, as a run does), and prints the wall time, the particle-steps per
// second and a hash of every disc's x and vy after the last step: two builds
// that give the same hash stepped the same bits. With SOILBIN_DETAILS set in
// the environment it also prints the engine's details (summary.json's
// engine_details) on stderr. Settling the paper bed takes
// seconds, so BED_FILE keeps it: written on the first run, read on the next
// (a raw dump for this tool only, of the same scenario, the arrays in
// Discs::for_each_array's order; delete it when the scenario, the packing or
// that order changes). docs/performance.md shows how to alternate two builds.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include <omp.h>

#include "engines/engine.hpp"
#include "observers/progress.hpp"
#include "scenario/derived.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/prepare_packing.hpp"

using namespace soilbin;

namespace {

template <class T>
void put(std::ofstream& out, const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}

template <class T>
void get(std::ifstream& in, std::vector<T>& v) {
    std::uint64_t n = 0;
    in.read(reinterpret_cast<char*>(&n), sizeof n);
    v.resize(n);
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}

// Every per-disc array, then the bonds' discs, in one order for both directions.
template <class Stream, class Each>
void each_array(Discs& d, std::vector<std::int32_t>& bond_i, std::vector<std::int32_t>& bond_j,
                std::vector<double>& bond_es_N, Stream& s, Each each) {
    d.for_each_array([&](auto& v) { each(s, v); });
    each(s, bond_i);
    each(s, bond_j);
    each(s, bond_es_N);  // each bond's friction spring: the bed settled and the bed read step alike
}

World settled_bed(const Scenario& scenario, const std::string& bed_file) {
    World world;
    std::vector<std::int32_t> bond_i, bond_j;
    std::vector<double> bond_es_N;
    if (std::ifstream in{bed_file, std::ios::binary}; !bed_file.empty() && in) {
        each_array(world.discs, bond_i, bond_j, bond_es_N, in, [](std::ifstream& s, auto& v) { get(s, v); });
        if (!in || bond_es_N.size() != bond_i.size())
            throw std::runtime_error(bed_file + ": not a whole bed; delete it to settle again");
        for (std::size_t b = 0; b < bond_i.size(); ++b) world.bonds.install(bond_i[b], bond_j[b], bond_es_N[b]);
        world.tools = tools_at_start(scenario);
        return world;
    }
    Progress quiet(false);
    world = prepare_packing(scenario, quiet).world;
    if (!bed_file.empty()) {
        for (std::size_t b = 0; b < world.bonds.size(); ++b) {
            bond_i.push_back(world.bonds.first(static_cast<std::int32_t>(b)));
            bond_j.push_back(world.bonds.second(static_cast<std::int32_t>(b)));
            bond_es_N.push_back(world.bonds.shear_spring_N(static_cast<std::int32_t>(b)));
        }
        std::ofstream out{bed_file, std::ios::binary};
        each_array(world.discs, bond_i, bond_j, bond_es_N, out, [](std::ofstream& s, auto& v) { put(s, v); });
        if (!out) throw std::runtime_error("cannot write " + bed_file);
    }
    return world;
}

// FNV-1a over the bytes of x and vy.
std::uint64_t state_hash(const Discs& d) {
    std::uint64_t h = 1469598103934665603ull;
    for (const auto* v : {&d.x_m, &d.vy_m_per_s})
        for (const double value : *v) {
            const auto* bytes = reinterpret_cast<const unsigned char*>(&value);
            for (std::size_t k = 0; k < sizeof value; ++k) h = (h ^ bytes[k]) * 1099511628211ull;
        }
    return h;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 4 || argc > 5) {
        std::fprintf(stderr, "usage: %s SCENARIO STEPS THREADS [BED_FILE]\n", argv[0]);
        return 2;
    }
    try {
        const Scenario scenario = load_scenario(argv[1]);
        const int steps = std::stoi(argv[2]), threads = std::stoi(argv[3]);
        World world = settled_bed(scenario, argc == 5 ? argv[4] : "");
        omp_set_num_threads(threads);
        auto engine = make_engine("reference", scenario, std::move(world));
        const auto started = std::chrono::steady_clock::now();
        // As a run does (run_simulation.cpp): the discs' loads kept only on the steps the time series samples.
        const std::int64_t sample_every = steps_per_sample(scenario);
        for (int k = 1; k <= steps; ++k) {
            engine->keep_disc_loads(k % sample_every == 0);
            engine->step();
        }
        const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        const Discs& d = engine->world().discs;
        std::printf(
            "discs %zu steps %d threads %d wall %.3f s  %.2f M particle-steps/s  bonds broken %zu  hash %016llx\n",
            d.size(), steps, threads, wall_s, static_cast<double>(d.size()) * steps / wall_s * 1e-6,
            engine->world().bonds.broken_total(), static_cast<unsigned long long>(state_hash(d)));
        if (std::getenv("SOILBIN_DETAILS")) std::fprintf(stderr, "%s\n", engine->details().dump().c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "soilbin_step_hash: %s\n", e.what());
        return 1;
    }
}
