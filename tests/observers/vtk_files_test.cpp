// The VTK files for ParaView, read back by VTK itself (Debian's python3-vtk9,
// tests/observers/read_vtk.py): the frames' times, the counts and arrays, as
// a run writes them and as `soilbin vtk` makes them from the viewer's frames.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

using namespace soilbin::testing;
namespace fs = std::filesystem;

namespace {

nlohmann::json read_back(const fs::path& dir) {
    const std::string command =
        "/usr/bin/python3 " + std::string(SOILBIN_SOURCE_DIR) + "/tests/observers/read_vtk.py " + dir.string();
    std::string text;
    FILE* pipe = popen(command.c_str(), "r");
    char buffer[4096];
    while (fgets(buffer, sizeof buffer, pipe)) text += buffer;
    REQUIRE(pclose(pipe) == 0);
    return nlohmann::json::parse(text);
}

void check_frames(const nlohmann::json& vtk, const nlohmann::json& summary, const nlohmann::json& frames) {
    const std::size_t discs = summary["elements"], bonds = summary["bonds_initial"];
    const std::size_t broken = bonds - summary["bonds_intact"].get<std::size_t>();
    for (const char* what : {"discs", "bonds", "tools"}) {
        REQUIRE(vtk[what].size() == frames["frame_count"].get<std::size_t>());
        for (std::size_t f = 0; f < vtk[what].size(); ++f)
            CHECK(vtk[what][f]["time_s"].get<double>() == Approx(frames["times_s"][f].get<double>()).margin(1e-9));
    }
    const auto& first = vtk["discs"].front();
    CHECK(first["points"] == discs);
    CHECK(first["verts"] == discs);
    for (const char* array :
         {"radius_m", "type", "velocity_m_per_s", "spin_rad_per_s", "displacement_m", "broken_bonds"})
        CHECK(first["arrays"][array]["tuples"] == discs);
    CHECK(first["arrays"]["radius_m"]["range"][0].get<double>() == Approx(0.0035));
    CHECK(first["arrays"]["radius_m"]["range"][1].get<double>() == Approx(0.004));
    CHECK(first["arrays"]["broken_bonds"]["sum"] == 0);
    // The last frame is the end of the run: its broken bonds are the summary's.
    const auto& last_bonds = vtk["bonds"].back();
    CHECK(last_bonds["lines"] == bonds);
    CHECK(last_bonds["arrays"]["state"]["sum"].get<double>() == static_cast<double>(broken));
    CHECK(vtk["discs"].back()["arrays"]["broken_bonds"]["sum"].get<double>() == 2.0 * static_cast<double>(broken));
    CHECK(vtk["tools"].back()["polys"] == 1);  // the blade: one convex piece
}

}  // namespace

TEST_CASE("the VTK files read back in VTK with the run's counts, arrays and times", "[observers][vtk]") {
    const fs::path out = fs::temp_directory_path() / "soilbin-vtk-test";
    fs::remove_all(out);
    const auto run = run_soilbin("run scenarios/teaching/04-blade-cutting.toml --out " + out.string() +
                                 " --set run.duration_s=0.2 --set run.vtk_every_s=0.05 --set run.frames_every_s=0.05"
                                 " --set run.snapshots_s=[0.0,0.2] --no-pictures --quiet");
    REQUIRE(run.exit_code == 0);
    const auto summary = nlohmann::json::parse(read_text((out / "summary.json").string()));
    const auto frames = nlohmann::json::parse(read_text((out / "frames.json").string()));
    check_frames(read_back(out), summary, frames);

    // `soilbin vtk` makes the same frames from the viewer's frames alone.
    const fs::path converted = out / "converted";
    fs::create_directories(converted);
    for (const char* file : {"frames.json", "frames.bin"}) fs::copy_file(out / file, converted / file);
    const auto vtk = run_soilbin("vtk " + converted.string());
    REQUIRE(vtk.exit_code == 0);
    check_frames(read_back(converted), summary, frames);
    CHECK(run_soilbin("vtk " + out.string() + "/vtk").exit_code == 2);  // a folder without frames
}
