// The viewer's frames (run.frames_every_s): how many, when, and that the
// bytes hold what the world held, read back independently of the writer.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "observers/frames_file.hpp"
#include "pictures/results_files.hpp"
#include "support/paper_soil.hpp"
#include "support/run_command.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {

template <typename T>
T read_at(const std::string& bytes, std::size_t offset) {
    T v;
    std::memcpy(&v, bytes.data() + offset, sizeof(T));
    return v;
}

}  // namespace

TEST_CASE("one frame at the start and one per interval, the last at or before the end", "[frames]") {
    CHECK(frame_count(1.3, 0.0065) == 201);  // the paper's runs: 1.3 s / 200 (199.99999... in doubles)
    CHECK(frame_count(0.05, 0.01) == 6);
    CHECK(frame_count(0.05, 0.03) == 2);
    CHECK(frame_count(0.05, 0.0) == 0);
    BinSettings paper_bin;
    paper_bin.width_m = 1.6;
    paper_bin.depth_m = 0.4;
    CHECK(position_quantum_m(paper_bin) == Approx(5e-5));  // 0.05 mm; +-32000 quanta reach +-1.6 m
    BinSettings wide = paper_bin;
    wide.width_m = 8.0;
    CHECK(position_quantum_m(wide) == Approx(8.0 / 32000));
}

TEST_CASE("a frame packs tool offsets, quantised positions and bond states in that order", "[frames]") {
    Scenario s = testing::paper_soil_scenario();
    s.run.duration_s = 0.01;
    s.run.frames_every_s = 0.005;
    s.bin.width_m = 1.6;  // the paper's bin: a 0.05 mm quantum
    s.bin.depth_m = 0.4;
    ToolSettings tool;
    tool.name = "shank";
    tool.pieces.push_back({{{0.0, 0.0}, {0.01, 0.0}, {0.0, 0.01}}});
    s.tools.push_back(tool);
    World w;
    testing::add_small_disc(w, {0.10, -0.20});
    testing::add_small_disc(w, {0.107, -0.20});
    testing::add_small_disc(w, {-0.31234, -0.05});
    w.bonds.install(0, 1);
    w.bonds.install(1, 2);
    w.tools = tools_at_start(s);

    FramesRecorder frames(s, w);
    // 8 bytes of tool offset, 3 x 4 of positions, 2 bond bytes: 22, padded to 24.
    CHECK(frames.frame_bytes() == 24);
    const double dt = s.run.dt_s;
    frames.observe(w, dt);
    for (int k = 1; k <= 250; ++k) {
        w.time_s = k * dt;
        w.discs.x_m[2] += 1e-5;
        w.tools[0].offset_m = {0.0, -1e-4 * k};
        if (k == 100) w.bonds.record_failure(1, bonds::FailureMode::shear_tension, w.time_s);
        frames.observe(w, dt);
    }
    REQUIRE(frames.taken() == 3);  // 0, 0.005 and 0.01 s
    const std::string& b = frames.bytes();
    REQUIRE(b.size() == 3 * 24);
    // Frame 1 is taken at step 125 (t = 0.005 s).
    CHECK(read_at<float>(b, 24 + 4) == Approx(-1e-4 * 125));
    CHECK(read_at<std::int16_t>(b, 24 + 8 + 8) == std::lround(-0.31234 / 5e-5 + 125 * 0.2));
    CHECK(read_at<std::int16_t>(b, 24 + 8 + 0) == 2000);   // 0.10 m
    CHECK(read_at<std::int16_t>(b, 24 + 8 + 2) == -4000);  // -0.20 m
    CHECK(b[24 + 20] == 0);
    CHECK(b[24 + 21] == 3);  // failed at step 100: shear under tension
    CHECK(b[21] == 0);       // intact at t = 0
}

TEST_CASE("a run writes frames.bin and frames.json, its last frame's bonds are bonds_final.csv", "[frames][slow]") {
    // Unique per process: ctest runs tests in parallel, and other build trees may too.
    const fs::path out = fs::temp_directory_path() / ("soilbin-frames-test-" + std::to_string(::getpid()));
    fs::remove_all(out);
    const auto r = testing::run_soilbin(
        "run scenarios/tests/small-bin.toml --quiet --no-pictures "
        "--set run.duration_s=0.05 --set run.frames_every_s=0.01 --out " +
        out.string());
    REQUIRE(r.exit_code == 0);
    const auto header = nlohmann::json::parse(testing::read_text((out / "frames.json").string()));
    const std::string bytes = testing::read_text((out / "frames.bin").string());
    const std::size_t frames = header["frame_count"], frame_bytes = header["binary"]["frame_bytes"];
    CHECK(frames == 6);  // floor(0.05 / 0.01) + 1
    CHECK(header["times_s"].size() == frames);
    CHECK(header["times_s"].back().get<double>() == Approx(0.05).margin(4e-5));
    CHECK(bytes.size() == frames * frame_bytes);

    const auto bonds = pictures::read_bonds(out / "bonds_final.csv");
    const auto final_discs = pictures::read_particles(out / "particles_final.csv");
    REQUIRE(header["bond_count"] == bonds.size());
    REQUIRE(header["disc_count"] == final_discs.size());
    const std::size_t last = (frames - 1) * frame_bytes;
    const std::size_t bond_at = header["binary"]["bond_states"]["offset"],
                      pos_at = header["binary"]["positions"]["offset"];
    std::size_t broken = 0;
    for (std::size_t k = 0; k < bonds.size(); ++k) {
        CHECK(static_cast<int>(bytes[last + bond_at + k]) == static_cast<int>(bonds[k].mode));
        broken += bonds[k].mode != bonds::FailureMode::none;
        CHECK(header["bond_ends"][2 * k] == bonds[k].i);
    }
    CHECK(broken > 0);  // the shank has broken some in 0.05 s, so the comparison means something
    const double q = header["binary"]["positions"]["quantum_m"];
    for (std::size_t k = 0; k < final_discs.size(); ++k) {
        CHECK(read_at<std::int16_t>(bytes, last + pos_at + 4 * k) * q ==
              Approx(final_discs.centre_m[k].x).margin(0.5 * q + 1e-9));
        CHECK(read_at<std::int16_t>(bytes, last + pos_at + 4 * k + 2) * q ==
              Approx(final_discs.centre_m[k].y).margin(0.5 * q + 1e-9));
    }
    for (const auto& entry : fs::directory_iterator(out)) CHECK_THAT(entry.path().string(), !Catch::Contains(".tmp"));
    fs::remove_all(out);
}
