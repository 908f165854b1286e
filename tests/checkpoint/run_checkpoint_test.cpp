// Checkpoints: a run killed at a random step and resumed writes the files an
// uninterrupted run writes; a checkpoint round-trips bit for bit; and one of
// another scenario, another format, damaged or cut short is refused, the folder left
// as it was.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "checkpoint/run_checkpoint.hpp"
#include "observers/atomic_file.hpp"
#include "scenario/load_scenario.hpp"
#include "support/run_command.hpp"

using namespace soilbin;
using soilbin::testing::read_text;
using soilbin::testing::run_soilbin;
using soilbin::testing::run_soilbin_killed_after;
using soilbin::testing::summary_physics;
namespace fs = std::filesystem;

namespace {

const fs::path scratch = fs::temp_directory_path() / "soilbin-checkpoint-test";

// The small bin for 0.4 s (10,000 steps, about 3 s), with every output a run
// keeps in memory (time series, snapshots, frames) or writes as it goes
// (VTK), and a checkpoint every 0.02 s.
const std::string run_args =
    "run scenarios/tests/small-bin.toml --quiet --no-pictures --set run.duration_s=0.4 --set run.frames_every_s=0.01 "
    "--set run.vtk_every_s=0.1 --set run.checkpoint_every_s=0.02";

// Starts the run, and kills it (kill -9) `delay_ms` after its first
// checkpoint appears; returns whether it was still running then.
bool killed_run(const fs::path& out, int threads, int delay_ms) {
    fs::remove_all(out);
    const int status =
        run_soilbin_killed_after(run_args + " --threads " + std::to_string(threads) + " --out " + out.string(),
                                 (out / "checkpoint.bin").string(), delay_ms / 1000.0);
    return status != 0 && !fs::exists(out / "summary.json");
}

// Every file under `a` has its twin under `b` with the same bytes (summary.json: the same physics).
void check_same_files(const fs::path& a, const fs::path& b) {
    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(a)) {
        if (!entry.is_regular_file()) continue;
        const fs::path twin = b / fs::relative(entry.path(), a);
        INFO(twin.string());
        REQUIRE(fs::exists(twin));
        if (entry.path().filename() == "summary.json")
            CHECK(summary_physics(entry.path().string()) == summary_physics(twin.string()));
        else
            CHECK(read_text(entry.path().string()) == read_text(twin.string()));
        ++files;
    }
    std::size_t twins = 0;
    for (const auto& entry : fs::recursive_directory_iterator(b)) twins += entry.is_regular_file();
    CHECK(twins == files);
    CHECK(files > 20);  // the results, snapshots/, frames and vtk/
}

}  // namespace

TEST_CASE("a run killed at a random step and resumed writes the uninterrupted run's files", "[checkpoint][cli]") {
    std::mt19937 random(std::random_device{}());
    for (const int threads : {1, 2}) {
        const fs::path whole = scratch / ("whole-" + std::to_string(threads));
        fs::remove_all(whole);
        REQUIRE(
            run_soilbin(run_args + " --threads " + std::to_string(threads) + " --out " + whole.string()).exit_code ==
            0);
        CHECK_FALSE(fs::exists(whole / "checkpoint.bin"));  // a finished run leaves none

        const fs::path cut = scratch / ("cut-" + std::to_string(threads));
        const int delay_ms = std::uniform_int_distribution<int>(0, 600)(random);
        INFO("threads " << threads << ", killed " << delay_ms << " ms after the first checkpoint");
        REQUIRE(killed_run(cut, threads, delay_ms));
        REQUIRE(fs::exists(cut / "checkpoint.bin"));
        const auto resumed =
            run_soilbin("run --resume " + cut.string() + " --threads " + std::to_string(threads) + " --no-pictures");
        INFO(resumed.output);
        REQUIRE(resumed.exit_code == 0);
        CHECK_THAT(resumed.output, Catch::Contains("resumed from"));
        CHECK_FALSE(fs::exists(cut / "checkpoint.bin"));
        check_same_files(whole, cut);
    }
}

TEST_CASE("a checkpoint of another scenario, format or length is refused, and left as it was", "[checkpoint][cli]") {
    const fs::path cut = scratch / "refused";
    REQUIRE(killed_run(cut, 2, 100));
    const fs::path file = cut / "checkpoint.bin";
    const std::string saved = read_text(file.string());
    const auto resume = [&](const std::string& extra) {
        return "run " + extra + " --resume " + cut.string() + " --quiet --no-pictures";
    };
    // Refused with `why`, the checkpoint as it was and nothing written beside it.
    const auto refused = [&](const std::string& arguments, const std::string& why) {
        const std::string before = read_text(file.string());
        const auto r = run_soilbin(arguments);
        INFO(r.output);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.output, Catch::Contains(why));
        CHECK(read_text(file.string()) == before);
        CHECK_FALSE(fs::exists(cut / "summary.json"));
    };
    // Another scenario, or the same with another value.
    refused(resume("scenarios/tests/compare-bin.toml"), "a checkpoint of another scenario");
    refused(resume("scenarios/tests/small-bin.toml --set run.duration_s=0.4 --set run.frames_every_s=0.01 "
                   "--set run.vtk_every_s=0.1 --set run.checkpoint_every_s=0.02 --set contact.dc=0.02"),
            "a checkpoint of another scenario");
    refused(resume("--engine plain"), "written by the reference engine");
    refused(resume("--set contact.dc=0.02"), "--set needs the scenario file");
    // Another format: the version after the 8-byte magic.
    std::string other = saved;
    other[8] = static_cast<char>(other[8] + 1);
    write_file_atomically(file, other);
    refused(resume(""), "a checkpoint of format 2");
    // Cut short, as a copy interrupted would leave it, or one byte changed; and not a checkpoint at all.
    write_file_atomically(file, saved.substr(0, saved.size() / 2));
    refused(resume(""), "a damaged or partly copied file");
    other = saved;
    other[other.size() / 2] = static_cast<char>(other[other.size() / 2] ^ 0x10);
    write_file_atomically(file, other);
    refused(resume(""), "its checksum does not match");
    write_file_atomically(file, "not a checkpoint");
    refused(resume(""), "not a soilbin checkpoint");
    write_file_atomically(file, saved);
    // A folder without one; an engine that cannot write them (refused before the bed is settled).
    CHECK_THAT(run_soilbin("run --resume " + scratch.string() + " --quiet").output, Catch::Contains("no checkpoint"));
    const fs::path box2d = scratch / "box2d";
    fs::remove_all(box2d);
    const auto b2d = run_soilbin(
        "run scenarios/tests/small-bin.toml --engine box2d --set run.checkpoint_every_s=0.01 --quiet --out " +
        box2d.string());
    CHECK(b2d.exit_code == 2);
    CHECK_THAT(b2d.output, Catch::Contains("cannot write checkpoints"));
    CHECK_FALSE(fs::exists(box2d));
    const auto compared = run_soilbin(
        "compare scenarios/tests/small-bin.toml --set run.checkpoint_every_s=0.01 --quiet --out " + box2d.string());
    CHECK(compared.exit_code == 2);
    CHECK_THAT(compared.output, Catch::Contains("compare writes no checkpoints"));
    CHECK_FALSE(fs::exists(box2d));
    // The checkpoint itself still resumes.
    const auto ok = run_soilbin(resume(""));
    INFO(ok.output);
    CHECK(ok.exit_code == 0);
}

TEST_CASE("a checkpoint reads back to the state it was written from", "[checkpoint]") {
    const Scenario s = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/small-bin.toml");
    RunCheckpoint c;
    c.header.scenario_toml = "# made here\nname = 'x'\n";
    c.header.engine = "reference";
    c.steps_done = 1234;
    c.packing.initial_discs = 3;
    c.packing.settled = true;
    c.settle_wall_time_s = 1.5;
    for (World* w : {&c.start, &c.now}) {
        for (int k = 0; k < 3; ++k) w->discs.add({0.01 * k, -0.1}, 0.004, 0.03, static_cast<std::uint8_t>(k % 2));
        w->bonds.install(0, 1, -0.0);
        w->bonds.install(1, 2, 0.25);
        w->tools = tools_at_start(s);
    }
    // Failures restored by bond index, the later one first: the first failure is still the earliest.
    c.now.bonds.record_failure(1, bonds::FailureMode::shear_tension, 0.3);
    c.now.bonds.record_failure(0, bonds::FailureMode::tensile, 0.5);
    c.now.discs.vx_m_per_s[2] = 1e-300;
    c.now.tools[0].offset_m = {0.001, -0.002};
    c.now.tools[0].work_on_soil_J = 7.25;
    c.now.time_s = 0.0496, c.now.step = 1234, c.now.touching_pairs = 2;
    c.contacts.pairs = {{0, 1, -0.0}, {1, 2, 3.5}};
    c.contacts.walls_N.assign(4, std::vector<double>(3, 0.5));
    c.contacts.tools_N.assign(c.now.tools.size(), std::vector<double>(3, -1.0));
    c.recorders = std::string("\0recorders\xff", 11);

    fs::create_directories(scratch);
    const fs::path file = scratch / "round-trip.bin", again = scratch / "round-trip-again.bin";
    write_checkpoint(file, c);
    const RunCheckpoint r = read_checkpoint(file, s);
    write_checkpoint(again, r);
    CHECK(read_text(file.string()) == read_text(again.string()));
    CHECK(read_checkpoint_header(file).scenario_toml == c.header.scenario_toml);
    CHECK(r.steps_done == 1234);
    CHECK(r.packing.initial_discs == 3);
    CHECK(r.now.bonds.first_failure_time_s() == 0.3);
    CHECK(r.now.bonds.broken_count(bonds::FailureMode::tensile) == 1);
    CHECK(r.now.bonds.intact(0) == false);
    CHECK(r.start.bonds.intact(0));
    CHECK(std::signbit(r.now.bonds.shear_spring_N(0)));
    CHECK(std::signbit(r.contacts.pairs[0].es_N));
    CHECK(r.now.discs.vx_m_per_s[2] == 1e-300);
    CHECK(r.now.tools[0].work_on_soil_J == 7.25);
    CHECK(r.now.tools[0].settings.name == s.tools[0].name);
    CHECK(r.recorders == c.recorders);
    // The scenario's fingerprint ignores the comment line naming the command.
    CHECK(scenario_fingerprint("# a.toml as run\nname = 'x'\n") ==
          scenario_fingerprint("# b.toml as run, --set x\nname = 'x'\n"));
    CHECK(scenario_fingerprint("# a\nname = 'x'\n") != scenario_fingerprint("# a\nname = 'y'\n"));
}
