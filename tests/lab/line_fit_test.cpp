// The lab's fits: a stiffness from points on a line, and the Mohr-Coulomb
// envelope through peaks made from a known friction angle and cohesion.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "lab/line_fit.hpp"

using namespace soilbin::lab;

TEST_CASE("lab fits: a line through points on it, and its r2", "[lab]") {
    const Line line = fit_line({0.0, 1.0, 2.0, 3.0}, {1.0, 3.0, 5.0, 7.0});
    CHECK(line.slope == Approx(2.0));
    CHECK(line.intercept == Approx(1.0));
    CHECK(line.r2 == Approx(1.0));
    CHECK(std::isnan(fit_line({1.0, 1.0}, {0.0, 2.0}).slope));  // no spread in x: no line
    CHECK(fit_line({0.0, 1.0, 2.0, 3.0}, {0.0, 1.0, 0.0, 1.0}).r2 < 0.5);
}

TEST_CASE("lab fits: the Mohr-Coulomb envelope gives back its phi and c", "[lab]") {
    // sigma_1 = N sigma_3 + 2 c sqrt(N), N = tan^2(45 + phi/2): Table 1's soil.
    const double phi_deg = 50.9, c_Pa = 54.9e3;
    const double root_n = std::tan((45.0 + 0.5 * phi_deg) * std::numbers::pi / 180.0);
    std::vector<double> s3{25e3, 50e3, 100e3}, s1;
    for (const double s : s3) s1.push_back(root_n * root_n * s + 2.0 * c_Pa * root_n);
    const MohrCoulomb mc = fit_mohr_coulomb(s3, s1);
    CHECK(mc.friction_angle_deg == Approx(phi_deg).epsilon(1e-9));
    CHECK(mc.cohesion_Pa == Approx(c_Pa).epsilon(1e-9));
    // phi = 30 deg: N = 3 exactly; c = 0: the line passes through the origin.
    const MohrCoulomb sand = fit_mohr_coulomb({1e4, 2e4, 4e4}, {3e4, 6e4, 12e4});
    CHECK(sand.friction_angle_deg == Approx(30.0).epsilon(1e-9));
    CHECK(sand.cohesion_Pa == Approx(0.0).margin(1e-6));
}
