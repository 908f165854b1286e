#pragma once
// The lab tests on a specimen of the scenario's soil (docs/calibration.md):
//   bending   three-point, the paper's prism in section (section 2.5);
//   biaxial   one test per confining pressure, servo-controlled side walls;
//   tension   direct pull between two grips of held discs.
// Each loads a fresh copy of the one specimen, samples its curve every
// run.output_every_s, and returns the numbers for summary.json's "lab".
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "lab/specimen.hpp"
#include "observers/progress.hpp"

namespace soilbin::lab {

// One row per sample; the columns named, with their units (lab_curve.csv).
struct LabCurve {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
    std::vector<double> column(const std::string& name) const;
};

struct LabResult {
    nlohmann::json numbers;  // summary.json's "lab"
    LabCurve curve;
    World final_world;  // the last test's specimen at its end
};

LabResult bending_test(const Scenario& scenario, const Specimen& specimen, std::string_view engine, Progress& progress);
LabResult biaxial_test(const Scenario& scenario, const Specimen& specimen, std::string_view engine, Progress& progress);
LabResult tension_test(const Scenario& scenario, const Specimen& specimen, std::string_view engine, Progress& progress);

}  // namespace soilbin::lab
