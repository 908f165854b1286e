// The lab's biaxial test on small disordered specimens: a bed's friction
// angle grows with the elements' friction, and the confining pressure is
// what the servo-controlled walls hold.
#include <catch2/catch.hpp>

#include "lab/lab_runs.hpp"

using namespace soilbin;

namespace {

// A 10 x 20 cm grown bed of two disc sizes 1.4 apart, half and half, so that
// it stays disordered (nearly equal discs without friction order into a
// hexagonal crystal, strong by its geometry alone). Bonds that fail at once
// (C = 0, d_c = 1e-4): the bed is nearly cohesionless, its strength friction.
std::string loose_biaxial(double friction_deg) {
    return R"(
name = "lab-loose-biaxial"
[run]
dt_s = 4.0e-5
output_every_s = 0.0005
[lab]
kind = "biaxial"
specimen_width_m = 0.10
specimen_height_m = 0.20
confining_pressures_Pa = [25.0e3, 50.0e3, 100.0e3]
strain_rate_per_s = 0.1
max_strain = 0.08
[packing]
kind = "grown"
diameters_m = [0.0098, 0.007]
masses_kg = [0.0451, 0.0230]
fractions = [0.5, 0.5]
solid_fraction = 0.80
settle_s = 0.6
settle_damping_per_s = 20.0
settle_friction_deg = 50.9
[contact]
kn_N_per_m = 9.0e5
kt_N_per_m = 6.75e5
ks_N_per_m = 9.0e4
cohesion_N = 0.0
dc = 1.0e-4
friction_deg = )" +
           std::to_string(friction_deg) + "\n";
}

}  // namespace

TEST_CASE("lab biaxial: a cohesionless bed's friction angle grows with the elements' friction", "[lab]") {
    const nlohmann::json smooth = testing::run_lab_test(loose_biaxial(0.0), "biaxial-phi0");
    const nlohmann::json rough = testing::run_lab_test(loose_biaxial(60.0), "biaxial-phi60");
    // Measured over 3 seeds (one bed each): about 8 deg without friction and
    // 19 deg at 60 deg, each +-2 deg. The seed here is one draw of that.
    CHECK(rough["friction_angle_deg"].get<double>() > smooth["friction_angle_deg"].get<double>() + 4.0);
    for (const auto& test : rough["tests"]) {
        // The servo-controlled walls hold the confinement through the shear.
        const double confining = test["confining_Pa"].get<double>();
        CHECK(test["sigma3_mean_Pa"].get<double>() == Approx(confining).epsilon(0.02));
        CHECK(test["peak_deviator_Pa"].get<double>() > 0.0);
    }
}
