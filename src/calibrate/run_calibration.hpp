#pragma once
// `soilbin calibrate`: NLopt's derivative-free search over the parameters,
// each evaluation the ensemble mean of every target over the plan's seeds,
// run as sweeps (sweep/run_sweep.hpp) so that the seeds run --jobs at a time.
// The folder:
//   calibration_plan.json     which calibration it holds (another is refused)
//   evaluations/<k>/<target scenario>/   each evaluation's sweep, complete
//   calibration.csv           every evaluation: parameters, targets (mean, sd), objective
//   best.toml                 best_scenario with the best evaluation's values, runnable
//   report.md, plots/convergence.png
// Killed at any point, the same command resumes: the search is deterministic,
// so it asks for the same points again, and each point's sweep already done
// is read back instead of run.
#include <filesystem>
#include <string>
#include <vector>

#include "calibrate/calibration_plan.hpp"

namespace soilbin::calibrate {

struct CalibrateOptions {
    std::filesystem::path out_dir;
    std::string engine = "reference";
    int jobs = 1;
    int threads = 1;
    bool quiet = false;
};

struct TargetValue {
    double mean = 0.0, sd = 0.0;  // over the seeds (sd NaN for one seed)
    std::size_t n = 0;
};

struct Evaluation {
    std::vector<double> parameters;
    std::vector<TargetValue> targets;
    double objective = 0.0;  // sum of ((mean - value) / tolerance)^2
};

struct CalibrationResult {
    std::vector<Evaluation> evaluations;
    std::size_t best = 0;
    std::string stop_reason;
    double wall_time_s = 0.0;
};

// Runs (or resumes) the calibration and writes its folder.
CalibrationResult run_calibration(const CalibrationPlan& plan, const CalibrateOptions& options);

// The number at `path` ("lab.tests[0].peak_deviator_Pa") in a summary; NaN where there is none.
double summary_number(const nlohmann::json& summary, const std::string& path);

}  // namespace soilbin::calibrate
