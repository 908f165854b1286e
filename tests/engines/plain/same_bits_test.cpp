// The plain engine is the model's definition and the fast kernel its
// optimisation: a run gives the same bytes on either (the fast one on 1 and
// on 2 threads), on every teaching demo and on the start of each paper
// scenario. The runs share one settled bed (simulation/shared_bed.hpp), so
// only the run's engine differs.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenario/load_scenario.hpp"
#include "simulation/run_simulation.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {

std::string file_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Runs `file` (under scenarios/) on the fast engine on 2 threads, then on 1,
// then on the plain engine, from one bed, and holds the three to the same
// bytes in every file a run writes of its discs, bonds and tools.
void require_same_bytes(const std::string& file, const std::vector<std::string>& overrides) {
    const Scenario s = load_scenario(fs::path(SOILBIN_SOURCE_DIR) / "scenarios" / file, overrides);
    const fs::path root = fs::temp_directory_path() / ("soilbin-same-bits-" + s.name);
    fs::remove_all(root);
    auto run = [&](const std::string& engine, int threads) {
        RunOptions options;
        options.engine = engine;
        options.threads = threads;
        options.show_progress = false;
        options.out_dir = root / (engine + "-" + std::to_string(threads));
        options.shared_bed_file = root / "bed.bed";
        options.bed_key = s.name;
        run_simulation(s, options);
        return options.out_dir;
    };
    const fs::path fast2 = run("reference", 2), fast1 = run("reference", 1), plain = run("plain", 1);
    for (const char* name : {"particles_initial.csv", "particles_final.csv", "bonds_final.csv", "timeseries.csv"}) {
        INFO(file << ": " << name);
        const std::string expected = file_text(plain / name);
        REQUIRE(!expected.empty());
        CHECK(file_text(fast1 / name) == expected);
        CHECK(file_text(fast2 / name) == expected);
    }
    fs::remove_all(root);
}

}  // namespace

TEST_CASE("the plain and the fast engine write the same bytes on the bond demos", "[plain][same-bits]") {
    for (const char* demo : {"teaching/01-bond-in-tension.toml", "teaching/02-bond-in-shear-compression.toml",
                             "teaching/02-bond-in-shear-tension.toml"})
        require_same_bytes(demo, {});
}

TEST_CASE("the plain and the fast engine write the same bytes on the beam demo", "[plain][same-bits]") {
    require_same_bytes("teaching/03-beam-in-bending.toml", {});
}

TEST_CASE("the plain and the fast engine write the same bytes on the blade demo", "[plain][same-bits]") {
    require_same_bytes("teaching/04-blade-cutting.toml", {});
}

TEST_CASE("the plain and the fast engine write the same bytes on the shank demo", "[plain][same-bits]") {
    require_same_bytes("teaching/05-subsoiler-shank.toml", {});
}

// The paper's scenarios for their first 0.05 s (1,250 steps: the shanks are
// in the soil and bonds have broken), without frames, on a bed settled for
// 0.1 s instead of up to 0.9 s: the bits are compared here, not the physics.
TEST_CASE("the plain and the fast engine write the same bytes on the start of two-curved-shanks",
          "[plain][same-bits][paper]") {
    require_same_bytes("paper/two-curved-shanks.toml",
                       {"run.duration_s=0.05", "run.frames_every_s=0", "packing.settle_s=0.1"});
}

TEST_CASE("the plain and the fast engine write the same bytes on the start of center-chisel",
          "[plain][same-bits][paper]") {
    require_same_bytes("paper/center-chisel.toml",
                       {"run.duration_s=0.05", "run.frames_every_s=0", "packing.settle_s=0.1"});
}

TEST_CASE("the plain and the fast engine write the same bytes on the start of curved-shanks-and-chisel",
          "[plain][same-bits][paper]") {
    require_same_bytes("paper/curved-shanks-and-chisel.toml",
                       {"run.duration_s=0.05", "run.frames_every_s=0", "packing.settle_s=0.1"});
}
