#pragma once
// A calibration file (docs/calibration.md): the targets, each a number in a
// scenario's summary.json with the value it should take and its tolerance;
// the parameters, each a scenario key with its bounds and start; the seeds
// per evaluation and the optimizer. Read and checked whole before anything
// runs, every problem named with the file, the line and the entry.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace soilbin::calibrate {

struct Target {
    std::filesystem::path scenario;  // absolute
    std::vector<std::string> sets;   // --set overrides of this target's runs
    std::string path;                // in summary.json: "lab.friction_angle_deg", "tools[0].peak_force_N"
    double value = 0.0;
    double tolerance = 0.0;     // reached within it; the objective weighs ((mean - value) / tolerance)^2
    std::string label() const;  // "lab.friction_angle_deg of biaxial.toml"
};

struct Parameter {
    std::string key;  // a scenario key, as --set takes it
    double lower = 0.0, upper = 0.0, start = 0.0;
    bool log_scale = false;  // searched in log10(value): for a key that spans decades
};

enum class Optimizer { bobyqa, cobyla, sbplx };

struct CalibrationPlan {
    std::filesystem::path file;
    std::string name;
    std::vector<Target> targets;
    std::vector<Parameter> parameters;
    int seeds = 1;  // runs per evaluation and scenario: run.seed = 1..seeds
    Optimizer optimizer = Optimizer::bobyqa;
    int max_evaluations = 40;
    double parameter_tolerance = 1e-3;  // stop when a step changes every parameter by less than this share of its range
    std::filesystem::path
        best_scenario;  // best.toml is this scenario with the fitted values (default: the first target's)
    // What makes two calibrations the same, for a folder that holds one.
    nlohmann::json identity() const;
};

const char* optimizer_name(Optimizer optimizer);

// Throws std::invalid_argument listing every problem: unknown keys, missing
// ones, bounds out of order, a start outside its bounds, a log scale on a
// bound <= 0, and bounds that a target's scenario refuses (each scenario is
// loaded at each parameter's lower and upper value, the others at their starts).
CalibrationPlan load_calibration(const std::filesystem::path& file);

// The overrides that give a scenario these parameter values.
std::vector<std::string> parameter_overrides(const CalibrationPlan& plan, const std::vector<double>& values);

}  // namespace soilbin::calibrate
