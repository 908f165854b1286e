// The purpose-built float-against-double cases of docs/box2d-engine.md, so
// that what the docs say about them stays true.
#include <catch2/catch.hpp>

#include <filesystem>

#include "scenario/load_scenario.hpp"
#include "simulation/run_simulation.hpp"

using namespace soilbin;

namespace {
nlohmann::json run_case(const std::string& engine) {
    const Scenario s = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/loaded-bond.toml");
    RunOptions options;
    options.engine = engine;
    options.out_dir = std::filesystem::temp_directory_path() / ("soilbin-loaded-bond-" + engine);
    options.show_progress = false;
    return run_simulation(s, options);
}
}  // namespace

TEST_CASE("a bond pulled at 0.1 mm/s breaks when eq. 1 says, in double precision only", "[float]") {
    // Opening at 1e-4 m/s from an overlap of 1e-7 m; eq. 1 fails past
    // -0.005 * 0.007 m: after (3.5e-5 + 1e-7) / 1e-4 = 0.351 s.
    const auto reference = run_case("reference");
    CHECK(reference["bonds_broken"]["tensile"] == 1);
    CHECK(reference["first_failure_time_s"].get<double>() == Approx(0.351).margin(4e-5));
    // 0.70 m from Box2D's origin a float position cannot take 4e-9 m steps:
    // the disc never moves and the bond never breaks (docs/box2d-engine.md).
    const auto box2d = run_case("box2d");
    CHECK(box2d["bonds_broken"]["tensile"] == 0);
}
