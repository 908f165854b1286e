// The teaching demos and their pages stay together: every scenario in
// scenarios/teaching/ loads, has a page in docs/tutorials/ that runs it, and
// every picture a page shows exists and stays small enough to commit.
#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <set>

#include "calibrate/calibration_plan.hpp"
#include "support/run_command.hpp"
#include "teaching/teaching_runs.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {
const fs::path source = SOILBIN_SOURCE_DIR;
}  // namespace

TEST_CASE("every teaching scenario loads and is run by its tutorial page", "[teaching][docs]") {
    std::set<std::string> scenarios;
    for (const auto& entry : fs::directory_iterator(source / "scenarios/teaching"))
        if (entry.path().extension() == ".toml") scenarios.insert(entry.path().filename().string());
    REQUIRE(scenarios.size() >= 8);  // demos 1 to 6, demo 2 in two files, demo 6's calibration
    const std::string calibration = ".calibration.toml";
    for (const std::string& file : scenarios) {
        INFO(file);
        if (file.ends_with(calibration)) {  // a calibration (docs/calibration.md), named as its results are
            const auto plan = calibrate::load_calibration(source / "scenarios/teaching" / file);
            CHECK(plan.name == file.substr(0, file.size() - calibration.size()));
        } else {
            const Scenario s = testing::teaching_scenario(file);
            CHECK(s.name == fs::path(file).stem().string());  // results/<name>/ as the page says
        }
        // The page is the one whose number the scenario carries: 02-... -> docs/tutorials/02-*.md.
        bool run_by_a_page = false;
        for (const auto& page : fs::directory_iterator(source / "docs/tutorials"))
            if (page.path().filename().string().starts_with(file.substr(0, 3)) && page.path().extension() == ".md")
                run_by_a_page |=
                    testing::read_text(page.path().string()).find("scenarios/teaching/" + file) != std::string::npos;
        CHECK(run_by_a_page);
    }
}

TEST_CASE("every picture a tutorial page shows exists and is under 200 KB", "[teaching][docs]") {
    const std::regex image(R"(!\[[^\]]*\]\(([^)]+)\))");
    int pictures = 0;
    for (const auto& page : fs::directory_iterator(source / "docs/tutorials")) {
        if (page.path().extension() != ".md") continue;
        const std::string text = testing::read_text(page.path().string());
        for (auto m = std::sregex_iterator(text.begin(), text.end(), image); m != std::sregex_iterator(); ++m) {
            const fs::path picture = page.path().parent_path() / (*m)[1].str();
            INFO(page.path().filename().string() << ": " << (*m)[1].str());
            REQUIRE(fs::exists(picture));
            CHECK(fs::file_size(picture) < 200 * 1024);
            ++pictures;
        }
    }
    CHECK(pictures >= 10);
}
