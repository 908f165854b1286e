#pragma once
// Running the teaching demos (scenarios/teaching/) from the tests, small, and
// reading back what their tutorials (docs/tutorials/) tell a student to read.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <libfccp/csv.h>
#include <nlohmann/json.hpp>

#include "engines/engine.hpp"
#include "observers/progress.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/prepare_packing.hpp"
#include "simulation/run_simulation.hpp"

namespace soilbin::testing {

inline Scenario teaching_scenario(const std::string& file, const std::vector<std::string>& overrides = {}) {
    return load_scenario(std::filesystem::path(SOILBIN_SOURCE_DIR) / "scenarios/teaching" / file, overrides);
}

// The demo's bed, bonded, on the reference engine, ready to be stepped by hand.
inline std::unique_ptr<Engine> prepared_engine(const Scenario& s) {
    Progress quiet(false);
    PreparedPacking prepared = prepare_packing(s, quiet);
    return make_engine("reference", s, std::move(prepared.world));
}

// A whole run into a folder named by `tag`, unique per test (ctest -j runs
// tests side by side). Returns the folder.
inline std::filesystem::path run_demo(const Scenario& s, const std::string& tag,
                                      const std::string& engine = "reference") {
    RunOptions options;
    options.engine = engine;
    options.out_dir = std::filesystem::temp_directory_path() / ("soilbin-teaching-" + tag);
    options.show_progress = false;
    std::filesystem::remove_all(options.out_dir);
    run_simulation(s, options);
    return options.out_dir;
}

inline nlohmann::json read_summary(const std::filesystem::path& results) {
    std::ifstream in(results / "summary.json");
    return nlohmann::json::parse(in);
}

// Two columns of timeseries.csv.
inline std::pair<std::vector<double>, std::vector<double>> timeseries_columns(const std::filesystem::path& results,
                                                                              const std::string& a,
                                                                              const std::string& b) {
    io::CSVReader<2> in((results / "timeseries.csv").string());
    in.read_header(io::ignore_extra_column, a, b);
    std::vector<double> xs, ys;
    double x = 0, y = 0;
    while (in.read_row(x, y)) {
        xs.push_back(x);
        ys.push_back(y);
    }
    return {xs, ys};
}

// Least-squares slope of y against x over the samples with x in [lo, hi].
inline double fitted_slope(const std::vector<double>& x, const std::vector<double>& y, double lo, double hi) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
        if (x[k] < lo || x[k] > hi) continue;
        n += 1;
        sx += x[k];
        sy += y[k];
        sxx += x[k] * x[k];
        sxy += x[k] * y[k];
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// Each bond of a finished run: its midpoint in the bed at bonding (t = 0),
// whether it broke, and when.
struct BondAtBonding {
    double x_m, y_m;
    bool broken;
    double failure_time_s;  // +inf while intact
};

inline std::vector<BondAtBonding> bonds_at_bonding(const std::filesystem::path& results) {
    std::vector<double> xs, ys;
    {
        io::CSVReader<2> particles((results / "particles_initial.csv").string());
        particles.read_header(io::ignore_extra_column, "x_m", "y_m");
        double x = 0, y = 0;
        while (particles.read_row(x, y)) {
            xs.push_back(x);
            ys.push_back(y);
        }
    }
    io::CSVReader<4> in((results / "bonds_final.csv").string());
    in.read_header(io::ignore_extra_column, "i", "j", "state", "failure_time_s");
    std::vector<BondAtBonding> out;
    int i = 0, j = 0;
    std::string state, time;
    while (in.read_row(i, j, state, time)) {
        const bool broken = state == "broken";
        out.push_back({0.5 * (xs[i] + xs[j]), 0.5 * (ys[i] + ys[j]), broken, broken ? std::stod(time) : INFINITY});
    }
    return out;
}

}  // namespace soilbin::testing
