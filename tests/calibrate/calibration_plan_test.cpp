// A calibration file's mistakes, each named with its entry before anything runs.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "calibrate/calibration_plan.hpp"
#include "calibrate/run_calibration.hpp"
#include "support/run_command.hpp"

using namespace soilbin;

namespace {

// Demo 6's calibration with one line replaced (or added at the end).
std::string refusal(const std::string& from, const std::string& to) {
    std::ifstream in(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/teaching/06-calibrating-a-soil.calibration.toml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (from.empty())
        text += to;
    else
        text.replace(text.find(from), from.size(), to);
    const std::string path = std::string(SOILBIN_SOURCE_DIR) + "/scenarios/teaching/.calibration-test.toml";
    std::ofstream(path) << text;
    try {
        calibrate::load_calibration(path);
    } catch (const std::invalid_argument& e) {
        std::filesystem::remove(path);
        return e.what();
    }
    std::filesystem::remove(path);
    return "";
}

}  // namespace

TEST_CASE("calibration files: each mistake is named with its entry", "[calibrate]") {
    CHECK(refusal("seeds = 1 ", "max_evaluation = 3\nseeds = 1 ").find("unknown key 'max_evaluation'") !=
          std::string::npos);
    // d_c must lie in (0, 1): the scenario refuses the upper bound, and the message says which entry set it.
    const std::string bound = refusal("upper = 0.01", "upper = 1.5");
    CHECK(bound.find("parameters[1].upper = 1.5") != std::string::npos);
    CHECK(bound.find("contact.dc") != std::string::npos);
    CHECK(refusal("start = 0.0025 ", "start = 0.5 ").find("parameters[1].start = 0.5 must lie within") !=
          std::string::npos);
    CHECK(refusal("lower = 0.001", "lower = -1").find("scale = \"log\" needs lower > 0") != std::string::npos);
    const std::string nowhere = refusal("\nscenario = \"06-pull-test.toml\"", "\nscenario = \"nowhere.toml\"");
    INFO(nowhere);
    CHECK(nowhere.find("targets[0].scenario = \"nowhere.toml\": no such scenario file") != std::string::npos);
    CHECK(refusal("best_scenario = \"06-pull-test.toml\"", "best_scenario = \"gone.toml\"")
              .find("best_scenario = \"gone.toml\": no such scenario file") != std::string::npos);
    CHECK(refusal("key = \"contact.dc\"", "key = \"contact.dcc\"").find("contact.dcc") != std::string::npos);
}

TEST_CASE("calibration: a number is read from summary.json by its path", "[calibrate]") {
    const auto summary = nlohmann::json::parse(R"({"lab": {"tests": [{"peak_Pa": 3.5}], "phi_deg": 20}})");
    CHECK(calibrate::summary_number(summary, "lab.phi_deg") == 20.0);
    CHECK(calibrate::summary_number(summary, "lab.tests[0].peak_Pa") == 3.5);
    CHECK(std::isnan(calibrate::summary_number(summary, "lab.tests[1].peak_Pa")));
    CHECK(std::isnan(calibrate::summary_number(summary, "lab.nothing")));
}

TEST_CASE("calibration: a target path that is not in summary.json stops it after the first evaluation", "[calibrate]") {
    const std::string out = "/tmp/soilbin-calibration-bad-path";
    std::filesystem::remove_all(out);
    std::ifstream in(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/teaching/06-calibrating-a-soil.calibration.toml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("lab.strain_at_peak"), 18, "lab.strain_at_top");
    const std::string path = "scenarios/teaching/.calibration-path-test.toml";
    std::ofstream(std::string(SOILBIN_SOURCE_DIR) + "/" + path) << text;
    const auto run = testing::run_soilbin("calibrate " + path + " --out " + out + " --quiet");
    std::filesystem::remove(std::string(SOILBIN_SOURCE_DIR) + "/" + path);
    INFO(run.output);
    CHECK(run.exit_code == 2);
    CHECK(run.output.find("targets[1].path = \"lab.strain_at_top\" is not a number") != std::string::npos);
    CHECK(!std::filesystem::exists(out + "/evaluations/1"));  // stopped at the first evaluation
}
