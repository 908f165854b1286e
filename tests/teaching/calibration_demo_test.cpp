// Teaching demo 6 (docs/tutorials/06-calibrating-a-soil.md): the pull test's
// strength by hand, and the calibration that finds Table 2's k_t and d_c
// again from a start twice away, resumed without running anything again.
#include <catch2/catch.hpp>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "scenario/load_scenario.hpp"
#include "support/run_command.hpp"

using namespace soilbin;

TEST_CASE("demo 6: the pull test breaks the lattice at k_t d_c (r_i + r_j) per column (eqs. 1, 3)", "[teaching]") {
    const auto run = testing::run_soilbin(
        "run scenarios/teaching/06-pull-test.toml --out /tmp/soilbin-teaching-06-pull --quiet --no-pictures");
    REQUIRE(run.exit_code == 0);
    // Six columns of bonds, each breaking at 6.75e5 N/m x 0.005 x 7 mm = 23.6 N,
    // over the lattice's width (5 spacings + a diameter) times a = 0.15 m.
    const double strength_Pa = 6 * 6.75e5 * 0.005 * 0.007 / ((5 * 0.006999 + 0.007) * 0.15);
    CHECK(run.output.find("tensile_strength_Pa") != std::string::npos);
    const std::string text = testing::read_text("/tmp/soilbin-teaching-06-pull/summary.json");
    const auto summary = nlohmann::json::parse(text);
    CHECK(summary["lab"]["tensile_strength_Pa"].get<double>() == Approx(strength_Pa).epsilon(0.01));
}

TEST_CASE("demo 6: the calibration recovers Table 2's k_t and d_c from twice away, within 5%", "[teaching]") {
    const std::string out = "/tmp/soilbin-teaching-06-calibration";
    std::filesystem::remove_all(out);
    const std::string command = "calibrate scenarios/teaching/06-calibrating-a-soil.calibration.toml --out " + out;
    const auto first = testing::run_soilbin(command + " --quiet");
    REQUIRE(first.exit_code == 0);
    INFO(first.output);
    const Scenario best = load_scenario(out + "/best.toml");
    CHECK(best.contact.kt_N_per_m == Approx(6.75e5).epsilon(0.05));
    CHECK(best.contact.dc == Approx(0.005).epsilon(0.05));
    // Run again, it replays the search from the evaluations done: the same table, nothing run anew.
    const std::string table = testing::read_text(out + "/calibration.csv");
    const auto again = testing::run_soilbin(command);
    REQUIRE(again.exit_code == 0);
    CHECK(testing::read_text(out + "/calibration.csv") == table);
    CHECK(again.output.find("run ") == std::string::npos);  // no run's progress: every point was done
}
