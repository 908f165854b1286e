// soilbin compare on the small cross-check bin: the two engines agree within
// the default tolerances, and breaking the shear limit, the tool's speed or
// the unit conversion in one engine makes the comparison fail
// (docs/box2d-engine.md explains the tolerances).
#include <catch2/catch.hpp>

#include <filesystem>

#include "compare/compare_engines.hpp"
#include "engines/box2d/box2d_engine.hpp"
#include "scenario/load_scenario.hpp"
#include "support/run_command.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {

const std::string compare_bin = std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/compare-bin.toml";

CompareResult compare(const std::string& label, const std::vector<std::string>& box2d_overrides,
                      const EngineFactory& factory = {}) {
    const Scenario reference = load_scenario(compare_bin);
    const Scenario box2d = load_scenario(compare_bin, box2d_overrides);
    CompareOptions options;
    options.out_dir = fs::temp_directory_path() / ("soilbin-compare-" + label);
    options.show_progress = false;
    return compare_engines(reference, box2d, options, factory);
}

bool passed(const CompareResult& r, const std::string& metric) {
    for (const auto& m : r.report["metrics"])
        if (m["name"] == metric) return m["pass"].get<bool>();
    FAIL("no metric " << metric);
    return false;
}

}  // namespace

TEST_CASE("the two engines agree on the cross-check bin", "[compare][slow]") {
    const CompareResult r = compare("agree", {});
    for (const auto& m : r.report["metrics"]) {
        INFO(m["name"] << ": reference " << m["reference"] << ", box2d " << m["box2d"] << ", tolerance "
                       << m["tolerance"]);
        CHECK(m["pass"].get<bool>());
    }
    CHECK(r.pass);
    const fs::path out = fs::temp_directory_path() / "soilbin-compare-agree";
    CHECK_THAT(testing::read_text((out / "compare.md").string()), Catch::Contains("| metric |"));
    CHECK(fs::exists(out / "reference" / "bonds_final.csv"));
    CHECK(fs::exists(out / "box2d" / "summary.json"));
}

TEST_CASE("a broken shear limit in one engine fails the comparison", "[compare][slow]") {
    // No cohesion: eq. 5 becomes eq. 10, and bonds fail in shear at once.
    const CompareResult r = compare("shear", {"contact.cohesion_N=0"});
    CHECK_FALSE(r.pass);
    CHECK_FALSE(passed(r, "bonds_broken.shear_compression"));
}

TEST_CASE("a faster tool in one engine fails the comparison", "[compare][slow]") {
    // 19.5 Hz: three cycles in the two-cycle window, the tool 50% faster.
    const CompareResult r = compare("speed", {"tools[0].motion.frequency_Hz=19.5"});
    CHECK_FALSE(r.pass);
    CHECK_FALSE(passed(r, "tools.shank.peak_force"));
    CHECK_FALSE(passed(r, "tools.shank.work_on_soil"));
}

TEST_CASE("a broken unit conversion in the box2d engine fails the comparison", "[compare][slow]") {
    // The classic slip: torques scaled by the length factor once instead of twice.
    const CompareResult r = compare("units", {}, [](const Scenario& s, World w) -> std::unique_ptr<Engine> {
        box2d::UnitScale scale = box2d::UnitScale::for_length(s.box2d.units_per_m, -0.5 * s.bin.depth_m);
        scale.torque_per_Nm = scale.length_per_m;
        return std::make_unique<box2d::Box2dEngine>(s, std::move(w), scale);
    });
    CHECK_FALSE(r.pass);
}

TEST_CASE("a consistent change of Box2D's length unit still agrees", "[compare][slow]") {
    // Centimetres instead of millimetres: only float rounding and the broadphase margin change.
    CHECK(compare("centimetres", {"box2d.units_per_m=100"}).pass);
}

TEST_CASE("soilbin compare exits 1 when the engines differ", "[compare][cli]") {
    const auto r = testing::run_soilbin(
        "compare scenarios/tests/compare-bin.toml --quiet --set run.duration_s=0.02 "
        "--set-box2d contact.cohesion_N=0 --out " +
        (fs::temp_directory_path() / "soilbin-compare-cli").string());
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.output, Catch::Contains("FAIL"));
}
