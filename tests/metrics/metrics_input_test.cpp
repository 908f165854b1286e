// The metrics from a results folder equal those from the World that wrote it.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "metrics/failure_metrics.hpp"
#include "metrics/metrics_input.hpp"
#include "observers/final_state_csv.hpp"
#include "scenario/load_scenario.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {
void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }
}  // namespace

TEST_CASE("metrics recomputed from the saved files match those of the final World", "[metrics][input]") {
    const fs::path scenario_file = fs::path(SOILBIN_SOURCE_DIR) / "scenarios/tests/small-bin.toml";
    const Scenario s = load_scenario(scenario_file);
    // A lattice bed under the surface y = 0 and a V of broken bonds at 45 degrees
    // from the shank's tip at (-0.05, -0.08); the discs over the V rise 5 mm.
    World w;
    for (int j = 0; j < 30; ++j)
        for (int i = 0; i < 75; ++i)
            w.discs.add({-0.15 + 0.0025 + 0.004 * i, -0.12 + 0.0025 + 0.004 * j}, 0.0025, 0.03, 0);
    const pictures::DiscPositions initial = metrics::disc_positions(w.discs);
    for (int j = 0; j < 30; ++j)
        for (int i = 0; i < 75; ++i) {
            const int k = j * 75 + i;
            if (i + 1 < 75) w.bonds.install(k, k + 1);
            if (j + 1 < 30) w.bonds.install(k, k + 75);
        }
    for (std::size_t b = 0; b < w.bonds.size(); ++b) {
        const auto k = static_cast<std::int32_t>(b);
        const Vec2 p = 0.5 * (initial.centre_m[w.bonds.first(k)] + initial.centre_m[w.bonds.second(k)]);
        if (p.y > -0.08 && std::abs(p.x + 0.05) < 0.01 + (p.y + 0.08))
            w.bonds.record_failure(k, bonds::FailureMode::tensile, 0.1);
    }
    for (std::size_t k = 0; k < w.discs.size(); ++k)
        if (std::abs(w.discs.x_m[k] + 0.05) < 0.05) w.discs.y_m[k] += 0.005;
    w.tools = tools_at_start(s);
    w.tools[0].work_on_soil_J = 2.0;
    w.time_s = 0.2;

    const fs::path dir = fs::temp_directory_path() / "soilbin-metrics-input-test";
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(scenario_file, dir / "scenario.toml");
    write(dir / "particles_initial.csv", particles_csv([&] {
              Discs d = w.discs;
              for (std::size_t k = 0; k < d.size(); ++k) d.y_m[k] = initial.centre_m[k].y;
              return d;
          }()));
    write(dir / "particles_final.csv", particles_csv(w.discs));
    write(dir / "bonds_final.csv", bonds_csv(w.bonds));
    write(dir / "summary.json", R"({"simulated_time_s": 0.2, "tools": [{"name": "shank", "work_on_soil_J": 2.0}]})");

    const nlohmann::json live = metrics::failure_metrics(metrics::metrics_input(s, initial, w));
    const nlohmann::json saved = metrics::failure_metrics(metrics::metrics_input(dir));
    REQUIRE(live["failure_zones"][0]["area_m2"].get<double>() > 0.0);
    CHECK(saved["failure_zones"][0]["area_m2"].get<double>() ==
          Approx(live["failure_zones"][0]["area_m2"].get<double>()));
    CHECK(saved["failure_plane_angle_deg"][0]["angle_deg"].get<double>() ==
          Approx(live["failure_plane_angle_deg"][0]["angle_deg"].get<double>()));
    CHECK(live["failure_plane_angle_deg"][0]["angle_deg"].get<double>() == Approx(45.0).margin(1.5));
    CHECK(saved["surface_heave_m"][0]["max_m"].get<double>() == Approx(0.005));
    CHECK(saved["loosening"][0]["porosity_final"].get<double>() ==
          Approx(live["loosening"][0]["porosity_final"].get<double>()));
    CHECK(saved["undisturbed_broken_fraction"].get<double>() ==
          Approx(live["undisturbed_broken_fraction"].get<double>()));
    CHECK(saved["tools"][0]["work_J"].get<double>() == 2.0);
    CHECK(saved["tools"][0]["mean_power_W"] == live["tools"][0]["mean_power_W"]);
    fs::remove_all(dir);
}
