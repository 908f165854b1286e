// The lab's three-point bending on teaching demo 3's lattice beam: the
// stiffness a second code path measures (the demo reads the loader's force
// from its time series) and the tutorial's beam-theory estimate.
#include <catch2/catch.hpp>

#include "lab/lab_runs.hpp"
#include "scenario/load_scenario.hpp"

using namespace soilbin;

namespace {

// Demo 3's beam (196 bonded 7 mm discs, 8 rows, 17.5 cm x 4.85 cm) in a mould
// that holds it, on supports 22 spacings apart as in the demo; the file's
// discs are bonded as they lie (no settling), so nothing is pre-stressed.
std::string beam_lab() {
    return std::string(R"(
name = "lab-beam"
[run]
dt_s = 4.0e-5
gravity_m_per_s2 = 0.0
output_every_s = 0.001
[lab]
kind = "bending"
specimen_width_m = 0.18
specimen_height_m = 0.07
span_m = 0.153978
loading_velocity_m_per_s = 0.002
max_deflection_m = 0.0006
[packing]
kind = "file"
file = ")") +
           SOILBIN_SOURCE_DIR + R"(/scenarios/teaching/03-beam-in-bending.csv"
diameters_m = [0.008, 0.007]
masses_kg = [0.0302, 0.0230]
)" + testing::kTable2Contact;
}

}  // namespace

TEST_CASE("lab bending: demo 3's beam is as stiff as the demo measures and the beam theory estimates", "[lab]") {
    const nlohmann::json lab = testing::run_lab_test(beam_lab(), "beam");
    const double k = lab["stiffness_N_per_m"].get<double>();
    // docs/tutorials/03-beam-in-bending.md: 8.4e4 N/m by hand (good to about
    // 20 %), 8.8e4 N/m measured by the demo on its own supports.
    CHECK(k == Approx(8.4e4).epsilon(0.20));
    CHECK(k == Approx(8.8e4).epsilon(0.05));
    CHECK(lab["stiffness_fit_r2"].get<double>() > 0.99);
    // The model's beam is a = 15 cm thick; at the prism's 5 cm it is a third as stiff.
    CHECK(lab["stiffness_at_prism_thickness_N_per_m"].get<double>() == Approx(k / 3.0).epsilon(1e-12));
}

TEST_CASE("lab bending: doubling every spring doubles the beam's stiffness", "[lab]") {
    const double k1 = testing::run_lab_test(beam_lab(), "beam-k1")["stiffness_N_per_m"].get<double>();
    const double k2 = testing::run_lab_test(beam_lab(), "beam-k2",
                                            {"contact.kn_N_per_m=1.8e6", "contact.kt_N_per_m=1.35e6",
                                             "contact.ks_N_per_m=1.8e5"})["stiffness_N_per_m"]
                          .get<double>();
    CHECK(k2 / k1 == Approx(2.0).epsilon(0.05));
}

TEST_CASE("a lab scenario refuses what a lab test has no use for, naming the key", "[lab][scenario]") {
    const std::string soil = std::string(R"(
[packing]
kind = "grown"
diameters_m = [0.008, 0.007]
masses_kg = [0.0302, 0.0230]
fractions = [0.05, 0.95]
)") + testing::kTable2Contact;
    const auto errors = [&](const std::string& head) {
        try {
            load_scenario_from_string("name = \"lab\"\n" + head + soil, "lab.toml");
        } catch (const ScenarioError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string run = "[run]\ndt_s = 4e-5\n";
    const std::string biaxial =
        "[lab]\nkind = \"biaxial\"\nspecimen_width_m = 0.1\nspecimen_height_m = 0.2\n"
        "strain_rate_per_s = 0.1\nmax_strain = 0.1\n";
    CHECK(errors(run + biaxial + "confining_pressures_Pa = [1e4, 2e4, 4e4]\n").empty());
    CHECK_THAT(errors(run + biaxial + "confining_pressures_Pa = [1e4, 2e4]\n"),
               Catch::Contains("a Mohr-Coulomb fit needs at least 3"));
    CHECK_THAT(
        errors("[run]\ndt_s = 4e-5\nduration_s = 1.0\n" + biaxial + "confining_pressures_Pa = [1e4, 2e4, 4e4]\n"),
        Catch::Contains("run.duration_s: a lab test runs until its loading ends"));
    CHECK_THAT(
        errors(run + "[bin]\nwidth_m = 1.0\ndepth_m = 0.4\n" + biaxial + "confining_pressures_Pa = [1e4, 2e4, 4e4]\n"),
        Catch::Contains("bin: a lab test has no bin and no tools"));
    CHECK_THAT(errors(run + "[lab]\nkind = \"bending\"\nspecimen_width_m = 0.15\nspecimen_height_m = 0.05\n"
                            "span_m = 0.2\nloading_velocity_m_per_s = 0.002\nmax_deflection_m = 0.005\n"),
               Catch::Contains("lab.span_m = 0.2 must be less than lab.specimen_width_m = 0.15"));
    CHECK_THAT(errors(run + "[lab]\nkind = \"bend\"\nspecimen_width_m = 0.15\nspecimen_height_m = 0.05\n"),
               Catch::Contains("bending"));
}
