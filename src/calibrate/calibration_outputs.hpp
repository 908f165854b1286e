#pragma once
// The files a calibration writes after each evaluation (run_calibration.hpp
// lists them), each whole: a search stopped at any point leaves them true
// of the evaluations done.
#include <filesystem>

#include "calibrate/run_calibration.hpp"

namespace soilbin::calibrate {

void write_calibration_outputs(const CalibrationPlan& plan, const std::filesystem::path& out_dir,
                               const CalibrationResult& result);

}  // namespace soilbin::calibrate
