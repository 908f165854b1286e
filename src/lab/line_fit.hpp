#pragma once
// Least-squares straight lines for the lab tests' numbers: a stiffness from
// a curve's linear part, a Mohr-Coulomb envelope through peaks.
#include <vector>

namespace soilbin::lab {

struct Line {
    double slope = 0.0, intercept = 0.0;
    double r2 = 0.0;  // the share of the y variance it explains (1 for points on the line)
    std::size_t points = 0;
};

// y = intercept + slope x through the points; NaN slope and intercept with fewer than two distinct x.
Line fit_line(const std::vector<double>& x, const std::vector<double>& y);

// The Mohr-Coulomb envelope in the principal stresses at failure (compression
// positive): sigma_1 = N sigma_3 + 2 c sqrt(N), N = tan^2(45 deg + phi / 2),
// fitted by least squares through the peaks (sigma_3, sigma_1).
struct MohrCoulomb {
    double friction_angle_deg = 0.0;
    double cohesion_Pa = 0.0;
    double r2 = 0.0;
};
MohrCoulomb fit_mohr_coulomb(const std::vector<double>& sigma3_Pa, const std::vector<double>& sigma1_Pa);

}  // namespace soilbin::lab
