// The lab's direct pull on a square lattice of bonded discs, where the
// tensile strength follows from eqs. 1 and 3 by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "lab/lab_runs.hpp"

using namespace soilbin;

namespace {

constexpr double kR_m = 0.0035, kSpacing_m = 2 * kR_m - 1e-6;  // 1 um of overlap: every neighbour bonded
constexpr int kColumns = 6, kRows = 12;

// A square lattice: each disc bonded to the one above and the one beside it,
// none on the diagonals (sqrt(2) spacings apart). Written beside the run.
std::string square_lattice_file() {
    const std::string path = "/tmp/soilbin-lab-square-lattice.csv";
    std::ofstream out(path);
    out << "x_m,y_m,r_m\n";
    for (int row = 0; row < kRows; ++row)
        for (int c = 0; c < kColumns; ++c)
            out << (c - 0.5 * (kColumns - 1)) * kSpacing_m << "," << -0.09 + row * kSpacing_m << "," << kR_m << "\n";
    return path;
}

}  // namespace

TEST_CASE("lab tension: a square lattice breaks at k_t d_c (r_i + r_j) per column (eqs. 1, 3)", "[lab]") {
    const std::string toml = R"(
name = "lab-square-pull"
[run]
dt_s = 4.0e-5
gravity_m_per_s2 = 0.0
output_every_s = 0.0002
[lab]
kind = "tension"
specimen_width_m = 0.05
specimen_height_m = 0.10
element_thickness_m = 0.15
strain_rate_per_s = 0.05
max_strain = 0.02
[packing]
kind = "file"
file = ")" + square_lattice_file() +
                             R"("
diameters_m = [0.007]
masses_kg = [0.0230]
)" + testing::kTable2Contact;
    const nlohmann::json lab = testing::run_lab_test(toml, "square-pull");
    // A column's bonds carry the pull in series: each opens by the same
    // amount and breaks (eq. 1) when it reaches d_c (r_i + r_j), pulling with
    // k_t times that (eq. 3). Six columns over the lattice's width times a.
    const double column_N = 6.75e5 * 0.005 * (2 * kR_m);
    const double width_m = (kColumns - 1) * kSpacing_m + 2 * kR_m;
    const double strength_Pa = kColumns * column_N / (width_m * 0.15);
    CHECK(lab["tensile_strength_Pa"].get<double>() == Approx(strength_Pa).epsilon(0.03));
    CHECK(lab["bonds_broken"].get<int>() >= kColumns);
    // Before it breaks, each column stretches by d_c (r_i + r_j) per bond:
    // the strain at the peak is d_c over the bond length, whatever the rows.
    CHECK(lab["strain_at_peak"].get<double>() == Approx(0.005).epsilon(0.1));
}
