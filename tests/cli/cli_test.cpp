// The command as a user meets it: exit codes, messages, and what it writes.
#include <catch2/catch.hpp>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

using soilbin::testing::read_text;
using soilbin::testing::run_soilbin;
namespace fs = std::filesystem;

namespace {
const fs::path scratch = fs::temp_directory_path() / "soilbin-cli-test";
const std::string small_bin = "scenarios/tests/small-bin.toml";
}  // namespace

TEST_CASE("info validates and prints the derived quantities", "[cli]") {
    const auto r = run_soilbin("info scenarios/paper/two-curved-shanks.toml");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("eq. 11 bound 7.43e-05 s"));
    CHECK_THAT(r.output, Catch::Contains("eta_n = 203.5"));
    CHECK_THAT(r.output, Catch::Contains("32500 for 1.300 s"));
}

TEST_CASE("a scenario that fails validation is refused and nothing is written", "[cli]") {
    const fs::path out = scratch / "refused";
    fs::remove_all(out);
    const auto r = run_soilbin("run " + small_bin + " --set contact.dc=1.5 --out " + out.string());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("contact.dc"));
    CHECK_FALSE(fs::exists(out));
    const auto unstable = run_soilbin("run " + small_bin + " --set run.dt_s=1e-3 --out " + out.string());
    CHECK(unstable.exit_code == 2);
    CHECK_THAT(unstable.output, Catch::Contains("run.dt_s"));
    CHECK_FALSE(fs::exists(out));
}

TEST_CASE("the box2d engine runs the same scenario and reports what is its own", "[cli]") {
    const fs::path out = scratch / "box2d";
    const auto r =
        run_soilbin("run " + small_bin + " --quiet --engine box2d --set run.duration_s=0.01 --out " + out.string());
    REQUIRE(r.exit_code == 0);
    const auto summary = nlohmann::json::parse(read_text((out / "summary.json").string()));
    CHECK(summary["engine"] == "box2d");
    CHECK(summary["engine_details"]["units_per_m"] == 1000.0);
    // A packed bed lists more disc pairs than discs; Box2D's own contacts are the walls' and tools' alone.
    CHECK(summary["engine_details"]["disc_pairs_listed"].get<int>() > summary["elements"].get<int>());
    CHECK(summary["engine_details"]["box2d_contacts_last_step"].get<int>() < summary["elements"].get<int>());
    const auto unknown = run_soilbin("run " + small_bin + " --engine chipmunk --out " + (scratch / "x").string());
    CHECK(unknown.exit_code == 2);
    CHECK_THAT(unknown.output, Catch::Contains("unknown engine"));
}

TEST_CASE("a run writes whole results, and the same seed gives the same bonds byte for byte", "[cli][slow]") {
    const std::string args = "run " + small_bin + " --quiet --set run.duration_s=0.05 --out ";
    const fs::path a = scratch / "a", b = scratch / "b";
    REQUIRE(run_soilbin(args + a.string()).exit_code == 0);
    REQUIRE(run_soilbin(args + b.string()).exit_code == 0);
    for (const char* file : {"summary.json", "timeseries.csv", "particles_initial.csv", "particles_final.csv",
                             "bonds_final.csv", "scenario.toml"})
        CHECK(fs::exists(a / file));
    for (const auto& entry : fs::directory_iterator(a)) CHECK_THAT(entry.path().string(), !Catch::Contains(".tmp"));
    const std::string bonds = read_text((a / "bonds_final.csv").string());
    CHECK(bonds.size() > 1000);
    CHECK(bonds == read_text((b / "bonds_final.csv").string()));

    const auto summary = nlohmann::json::parse(read_text((a / "summary.json").string()));
    for (const char* key : {"scenario", "engine", "elements", "bonds_initial", "bonds_intact", "bonds_broken", "steps",
                            "simulated_time_s", "wall_time_s", "particle_steps_per_second", "tools", "metrics"})
        CHECK(summary.contains(key));
    CHECK(summary["steps"] == 1250);  // 0.05 s / 4e-5 s
    const auto& broken = summary["bonds_broken"];
    CHECK(summary["bonds_intact"].get<int>() + broken["tensile"].get<int>() + broken["shear_compression"].get<int>() +
              broken["shear_tension"].get<int>() ==
          summary["bonds_initial"].get<int>());
}
