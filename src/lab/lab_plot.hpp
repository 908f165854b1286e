#pragma once
// plots/lab_curve.png: a lab test's curve (bending: load against deflection;
// biaxial: deviator stress against axial strain, one line per confining
// pressure; tension: stress against strain).
#include <filesystem>

#include "lab/lab_tests.hpp"

namespace soilbin::lab {

std::filesystem::path write_lab_plot(const std::filesystem::path& plots_dir, LabKind kind, const LabCurve& curve);

}  // namespace soilbin::lab
