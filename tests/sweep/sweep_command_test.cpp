// soilbin sweep as a user meets it: its points are ordinary runs, byte for
// byte; a killed sweep finishes with the same command and the same tables;
// bad input is refused with nothing written.
#include <catch2/catch.hpp>

#include <cstdlib>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

using soilbin::testing::read_text;
using soilbin::testing::run_soilbin;
using soilbin::testing::run_soilbin_killed_after;
using soilbin::testing::summary_physics;
namespace fs = std::filesystem;

namespace {
const fs::path scratch = fs::temp_directory_path() / "soilbin-sweep-test";
// Six points of about a second each on the small bin.
const std::string sweep_args =
    "sweep scenarios/tests/small-bin.toml --set run.duration_s=0.02 --set run.frames_every_s=0 "
    "--vary contact.dc=0.003,0.01,0.05 --seeds 2";

// A summary without what measures the machine (wall times, speed).
nlohmann::json physics_of(const fs::path& summary) { return summary_physics(summary.string()); }

void check_same_tables(const fs::path& a, const fs::path& b) {
    for (const char* table : {"sweep.csv", "sweep_summary.csv"})
        CHECK(read_text((a / table).string()) == read_text((b / table).string()));
}
}  // namespace

TEST_CASE("a sweep's points are the runs `soilbin run` makes, whatever the jobs", "[sweep][cli]") {
    const fs::path out = scratch / "jobs2";
    fs::remove_all(out);
    const auto r = run_soilbin(sweep_args + " --jobs 2 --out " + out.string());
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("6 points, 0 failed"));
    const auto sweep = nlohmann::json::parse(read_text((out / "sweep.json").string()));
    CHECK(sweep["points_done"] == 6);
    CHECK(sweep["grid_points"].size() == 3);
    // A row per run and per grid point, plus the headers.
    const std::string runs = read_text((out / "sweep.csv").string()),
                      summary = read_text((out / "sweep_summary.csv").string());
    CHECK(std::count(runs.begin(), runs.end(), '\n') == 7);
    CHECK(std::count(summary.begin(), summary.end(), '\n') == 4);
    CHECK_THAT(summary, Catch::Contains("bonds_broken.tensile.mean"));
    // What to look at: each headline metric against d_c, per tool where it is a tool's; a panel a d_c.
    CHECK(fs::exists(out / "plots" / "bonds_broken.tensile_vs_contact.dc.png"));
    CHECK(fs::exists(out / "plots" / "metrics.failure_zones.area_m2_vs_contact.dc.png"));
    CHECK(fs::exists(out / "plots" / "tools.work_on_soil_J_vs_contact.dc.png"));
    CHECK(fs::exists(out / "montage.png"));

    const fs::path own = scratch / "own-run";
    fs::remove_all(own);
    REQUIRE(run_soilbin("run scenarios/tests/small-bin.toml --set run.duration_s=0.02 --set run.frames_every_s=0 "
                        "--set contact.dc=0.05 --set run.seed=2 --no-pictures --quiet --out " +
                        own.string())
                .exit_code == 0);
    const fs::path point = out / "points" / "5_contact.dc=0.05_run.seed=2";
    for (const char* file :
         {"particles_initial.csv", "particles_final.csv", "bonds_final.csv", "timeseries.csv", "scenario.toml"})
        CHECK(read_text((point / file).string()) == read_text((own / file).string()));
    CHECK(physics_of(point / "summary.json") == physics_of(own / "summary.json"));
    // ... though it started from the bed point 1 settled (same seed, another d_c): one bed a seed.
    CHECK_THAT(read_text((out / "logs" / "5_contact.dc=0.05_run.seed=2.log").string()),
               Catch::Contains("the shared bed"));
    CHECK(std::distance(fs::directory_iterator(out / "beds"), fs::directory_iterator()) == 2);

    // Run again: every point is done, nothing runs, the same tables.
    const fs::path copy = scratch / "jobs2-tables";
    fs::remove_all(copy);
    fs::create_directories(copy);
    for (const char* table : {"sweep.csv", "sweep_summary.csv"}) fs::copy_file(out / table, copy / table);
    const auto again = run_soilbin(sweep_args + " --out " + out.string());
    CHECK(again.exit_code == 0);
    CHECK_THAT(again.output, Catch::Contains("6 done before, 0 to run"));
    check_same_tables(out, copy);

    {  // killed in the middle, the same command finishes the rest and writes the same tables
        const fs::path killed = scratch / "killed";
        fs::remove_all(killed);
        // One point at a time, the whole process group killed as soon as the
        // first point has saved its settled bed: the kill lands with that
        // point running, however fast the machine (the points after a bed
        // are quick).
        const int cut = run_soilbin_killed_after(sweep_args + " --jobs 1 --out " + killed.string(),
                                                 killed.string() + "/beds/*.bed", 0.0);
        CHECK(cut != 0);
        CHECK_FALSE(fs::exists(killed / "sweep.csv"));
        const auto resumed = run_soilbin(sweep_args + " --jobs 2 --out " + killed.string());
        REQUIRE(resumed.exit_code == 0);
        check_same_tables(out, killed);
        for (const auto& entry : fs::directory_iterator(killed / "points"))
            CHECK(entry.path().extension() != ".partial");
    }

    {  // a folder holding another sweep is refused, and left as it was
        const auto other = run_soilbin(sweep_args + " --vary run.duration_s=0.01,0.02 --out " + out.string());
        CHECK(other.exit_code == 2);
        CHECK_THAT(other.output, Catch::Contains("holds a different sweep"));
        check_same_tables(out, copy);
    }
}

TEST_CASE("a sweep refuses bad input before it writes anything", "[sweep][cli]") {
    const fs::path out = scratch / "refused";
    fs::remove_all(out);
    const std::string base = "sweep scenarios/tests/small-bin.toml --out " + out.string();
    for (const std::string& bad :
         {std::string(" --vary contact.nope=1,2"), std::string(" --vary contact.dc=0.003,1.5"),
          std::string(" --vary contact.dc="), std::string(" --vary contact.dc=0.1 --seeds 10001"),
          std::string(" --vary contact.dc=0.01 --engine nope")}) {
        const auto r = run_soilbin(base + bad);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.output, Catch::Contains("soilbin:"));
        CHECK_FALSE(fs::exists(out));
    }
    const fs::path not_a_sweep = scratch / "not-a-sweep";
    fs::create_directories(not_a_sweep);
    std::ofstream(not_a_sweep / "notes.txt") << "mine\n";
    const auto r =
        run_soilbin("sweep scenarios/tests/small-bin.toml --vary contact.dc=0.01 --out " + not_a_sweep.string());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("holds no sweep"));
}

TEST_CASE("a batch scheduler lists the points, runs them one by one and collects", "[sweep][cli]") {
    const fs::path out = scratch / "batch";
    fs::remove_all(out);
    const std::string args =
        "sweep scenarios/tests/small-bin.toml --set run.duration_s=0.01 --vary contact.dc=0.003,0.01 "
        "--out " +
        out.string();
    CHECK_THAT(run_soilbin(args + " --collect").output, Catch::Contains("holds no sweep"));
    const auto list = run_soilbin(args + " --list");
    CHECK(list.exit_code == 0);
    CHECK_THAT(list.output,
               Catch::Contains("1 1_contact.dc=0.01_run.seed=1 --set run.duration_s=0.01 --set contact.dc=0.01 "
                               "--set run.seed=1"));
    CHECK_FALSE(fs::exists(out));
    REQUIRE(run_soilbin(args + " --point 1 --quiet").exit_code == 0);
    const auto half = run_soilbin(args + " --collect");
    CHECK_THAT(half.output, Catch::Contains("1 of 2 points done"));
    REQUIRE(run_soilbin(args + " --point 0 --quiet").exit_code == 0);
    CHECK_THAT(run_soilbin(args + " --collect").output, Catch::Contains("2 of 2 points done"));
    CHECK(run_soilbin(args + " --point 2").exit_code == 2);
}

TEST_CASE("a sweep point killed after a checkpoint resumes from it", "[sweep][checkpoint][cli]") {
    const fs::path out = scratch / "checkpointed";
    fs::remove_all(out);
    const std::string args =
        "sweep scenarios/tests/small-bin.toml --vary contact.dc=0.01 --no-pictures --set run.duration_s=0.4 "
        "--set run.frames_every_s=0 --set run.checkpoint_every_s=0.02 --out " +
        out.string();
    // The sweep and its point killed together once the point has written a checkpoint.
    const std::string point_dir = out.string() + "/points/0_contact.dc=0.01_run.seed=1.partial";
    CHECK(run_soilbin_killed_after(args, point_dir + "/checkpoint.bin", 0.2) != 0);
    REQUIRE(fs::exists(point_dir + "/checkpoint.bin"));
    const auto again = run_soilbin(args);
    INFO(again.output);
    REQUIRE(again.exit_code == 0);
    const fs::path point = out / "points" / "0_contact.dc=0.01_run.seed=1";
    CHECK_THAT(read_text((out / "logs" / "0_contact.dc=0.01_run.seed=1.log").string()),
               Catch::Contains("resumed from"));
    // ... to the run `soilbin run` makes.
    const fs::path own = scratch / "checkpointed-own";
    fs::remove_all(own);
    REQUIRE(run_soilbin("run scenarios/tests/small-bin.toml --set contact.dc=0.01 --set run.seed=1 --set "
                        "run.duration_s=0.4 --set run.frames_every_s=0 --set run.checkpoint_every_s=0.02 "
                        "--no-pictures --quiet --out " +
                        own.string())
                .exit_code == 0);
    for (const char* file : {"particles_final.csv", "bonds_final.csv", "timeseries.csv"})
        CHECK(read_text((point / file).string()) == read_text((own / file).string()));
    CHECK(physics_of(point / "summary.json") == physics_of(own / "summary.json"));
}
