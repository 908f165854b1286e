// The lab's biaxial test: on a disordered bed, the friction angle grows with
// the elements' friction and the servo-controlled walls hold the confining
// pressure; on a bonded lattice, the modulus is the lattice formula's.
#include <catch2/catch.hpp>

#include <cmath>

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

namespace {

// A triangular lattice of 7 mm discs, 15 across, every neighbour bonded (a
// spacing 1 um less than a diameter, bonded as it lies: no gravity, no
// settling), frictionless, with k_t = k_np so that the bonds are one linear
// spring whichever way they are loaded.
std::string bonded_lattice(double ks_N_per_m) {
    return R"(
name = "lab-lattice-biaxial"
[run]
dt_s = 4.0e-5
gravity_m_per_s2 = 0.0
output_every_s = 0.0002
[lab]
kind = "biaxial"
specimen_width_m = 0.105
specimen_height_m = 0.28
confining_pressures_Pa = [20.0e3, 40.0e3, 80.0e3]
strain_rate_per_s = 0.05
max_strain = 0.004
[packing]
kind = "lattice"
diameters_m = [0.007]
masses_kg = [0.0230]
fractions = [1.0]
spacing_m = 0.006999
settle_s = 0.0
[contact]
kn_N_per_m = 9.0e5
kt_N_per_m = 9.0e5
friction_deg = 0.0
cohesion_N = 65.9
dc = 0.005
ks_N_per_m = )" +
           std::to_string(ks_N_per_m) + "\n";
}

// The modulus the platens see: the lattice's E = 2 sqrt(3) k_n (k_n + k_s) /
// (3 k_n + k_s) per unit thickness (affine deformation), in series with the
// contacts of the 15 discs against each platen (k_n each), over the height
// H between the platens, width W and thickness a.
double lattice_modulus_Pa(double kn, double ks, double height_m) {
    const double e_sheet = 2.0 * std::sqrt(3.0) * kn * (kn + ks) / (3.0 * kn + ks), w = 0.105, a = 0.15;
    const double compliance = height_m / (e_sheet * w) + 2.0 / (15.0 * kn);
    return height_m / (a * w * compliance);
}

}  // namespace

TEST_CASE("lab biaxial: a bonded lattice's modulus is the lattice formula's", "[lab]") {
    const nlohmann::json soft = testing::run_lab_test(bonded_lattice(9.0e4), "lattice-ks-tenth");
    const nlohmann::json stiff = testing::run_lab_test(bonded_lattice(9.0e5), "lattice-ks-equal");
    const double height_m = soft["specimen"]["height_m"].get<double>();
    for (std::size_t t = 0; t < 3; ++t) {
        const double e_soft = soft["tests"][t]["modulus_Pa"].get<double>();
        const double e_stiff = stiff["tests"][t]["modulus_Pa"].get<double>();
        // Measured 6.5 MPa against 6.95 MPa: the lattice's edges, where every
        // other row stops half a disc short of the walls, are a little softer.
        CHECK(e_soft == Approx(lattice_modulus_Pa(9.0e5, 9.0e4, height_m)).epsilon(0.10));
        // The shear springs' share, which the edges do not change: within 3 %.
        CHECK(e_stiff / e_soft ==
              Approx(lattice_modulus_Pa(9.0e5, 9.0e5, height_m) / lattice_modulus_Pa(9.0e5, 9.0e4, height_m))
                  .epsilon(0.03));
        CHECK(soft["tests"][t]["bonds_broken"] == 0);
    }
}
