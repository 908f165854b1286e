// Bad input as a new user would give it: each refused with a plain message,
// before any settling, and nothing written (docs/reliability.md lists them).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "support/run_command.hpp"

using soilbin::testing::run_soilbin;
namespace fs = std::filesystem;

namespace {

const fs::path scratch = fs::temp_directory_path() / "soilbin-bad-input-test";
const std::string demo1 = "scenarios/teaching/01-bond-in-tension.toml";

// A packing file scenario (one 7 mm disc type, a 0.2 x 0.1 m bin) around `rows` of CSV.
std::string packing_scenario(const std::string& name, const std::string& rows) {
    fs::create_directories(scratch);
    std::ofstream(scratch / (name + ".csv")) << "x_m,y_m,r_m\n" << rows;
    const fs::path toml = scratch / (name + ".toml");
    std::ofstream(toml) << "name = \"" << name << "\"\n[run]\nduration_s = 0.01\ndt_s = 4e-5\n"
                        << "[bin]\nwidth_m = 0.2\ndepth_m = 0.1\n"
                        << "[packing]\nkind = \"file\"\nfile = \"" << name << ".csv\"\n"
                        << "diameters_m = [0.008]\nmasses_kg = [0.0302]\n"
                        << "[contact]\nkn_N_per_m = 9e5\nkt_N_per_m = 6.75e5\nks_N_per_m = 9e4\n"
                        << "friction_deg = 50.9\ncohesion_N = 65.9\ndc = 0.005\n";
    return toml.string();
}

}  // namespace

TEST_CASE("the options --threads and --jobs must be positive integers, and say so plainly", "[cli]") {
    for (const char* bad : {"0", "abc", "-3", "2.5"}) {
        const auto r = run_soilbin("run " + demo1 + " --threads " + bad);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.output, Catch::Contains("--threads: must be a positive integer"));
        CHECK(r.output.size() < 400);  // no 300-digit range
    }
    const auto jobs = run_soilbin("sweep " + demo1 + " --seeds 2 --jobs 0");
    CHECK(jobs.exit_code == 2);
    CHECK_THAT(jobs.output, Catch::Contains("--jobs: must be a positive integer"));
}

TEST_CASE("an --out naming a file is refused before anything runs", "[cli]") {
    fs::create_directories(scratch);
    const fs::path file = scratch / "a-file";
    std::ofstream(file) << "not a folder\n";
    const auto r = run_soilbin("run scenarios/paper/two-curved-shanks.toml --out " + file.string());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("is a file, not a folder"));
    CHECK_THAT(r.output, !Catch::Contains("settle"));  // refused before the bed is made
}

TEST_CASE("a scenario path that is a directory says so", "[cli]") {
    const auto r = run_soilbin("run scenarios/paper");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("scenarios/paper: is a directory"));
}

TEST_CASE("a packing file whose discs overlap or leave the bin is refused, naming the disc", "[cli]") {
    // 40 discs of 8 mm at 2.5 mm spacing: each overlaps its neighbours by 5.5 mm.
    std::string rows;
    for (int k = 0; k < 40; ++k) rows += std::to_string(-0.05 + 0.0025 * k) + ",-0.05,0.004\n";
    const fs::path out = scratch / "overlap-out";
    fs::remove_all(out);
    const auto overlap = run_soilbin("run " + packing_scenario("overlapping", rows) + " --out " + out.string());
    CHECK(overlap.exit_code == 2);
    CHECK_THAT(overlap.output, Catch::Contains("overlapping.csv:2: disc 0 overlaps disc 1"));
    CHECK_THAT(overlap.output, Catch::Contains("the largest overlap in the file is 5.5"));
    CHECK_FALSE(fs::exists(out));
    const auto outside = run_soilbin("run " + packing_scenario("outside", "0.0,-0.05,0.004\n0.099,-0.05,0.004\n"));
    CHECK(outside.exit_code == 2);
    CHECK_THAT(outside.output, Catch::Contains("outside.csv:3: disc 1"));
    CHECK_THAT(outside.output, Catch::Contains("lies outside the bin"));
    // Touching with a micrometre of overlap, as the teaching demos' files do, is fine.
    const auto touching =
        run_soilbin("info " + packing_scenario("touching", "0.0,-0.05,0.004\n0.007999,-0.05,0.004\n"));
    CHECK(touching.exit_code == 0);
}
