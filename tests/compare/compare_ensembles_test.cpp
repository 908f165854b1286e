// `soilbin compare --seeds` on the small cross-check bin: the hybrid lies
// within the reference kernel's own spread, and each broken engine (no
// cohesion, a faster tool, a torque conversion off by the length factor)
// falls outside it. The linear joints instead of Fig. 5's stay within the
// spread on this bin (83 tensile breaks against 66 +/- 4 with the band at
// 24): they are told apart on the paper's bin (docs/box2d-engine.md).
#include <catch2/catch.hpp>

#include <filesystem>

#include "compare/compare_ensembles.hpp"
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
    options.out_dir = fs::temp_directory_path() / ("soilbin-compare-seeds-" + label);
    options.show_progress = false;
    options.threads = 2;
    EnsembleOptions ensemble;
    ensemble.reference_members = 4;
    return compare_ensembles(reference, box2d, options, ensemble, factory);
}

std::string verdict(const CompareResult& r, const std::string& statistic) {
    for (const auto& s : r.report["statistics"])
        if (s["name"] == statistic) return s["verdict"];
    FAIL("no statistic " << statistic);
    return "";
}

void show(const CompareResult& r) {
    for (const auto& s : r.report["statistics"])
        UNSCOPED_INFO(s["name"] << ": reference " << s["reference"]["mean"] << " +/- " << s["reference"]["sd"]
                                << ", box2d " << s["box2d"]["mean"] << ", tolerance " << s["tolerance"] << ": "
                                << s["verdict"]);
}

}  // namespace

TEST_CASE("compare --seeds: the hybrid lies within the reference's spread on the cross-check bin",
          "[compare][ensemble][slow]") {
    const CompareResult r = compare("agree", {});
    show(r);
    CHECK(r.pass);
    // The members part within the run: trajectories are information there.
    REQUIRE(r.report["horizon_s"].is_number());
    CHECK(r.report["horizon_s"].get<double>() < 0.16);
    CHECK(verdict(r, "final_positions_rms") == "info");
    const fs::path out = fs::temp_directory_path() / "soilbin-compare-seeds-agree";
    for (const char* run : {"reference-1", "reference-4", "box2d"}) CHECK(fs::exists(out / run / "summary.json"));
    CHECK(fs::exists(out / "compare.md"));
}

TEST_CASE("compare --seeds fails a hybrid with no cohesion, a faster tool, linear joints or a broken torque",
          "[compare][ensemble][slow]") {
    SECTION("no cohesion: eq. 5 becomes eq. 10") {
        const CompareResult r = compare("shear", {"contact.cohesion_N=0"});
        show(r);
        CHECK_FALSE(r.pass);
        CHECK(verdict(r, "bonds_broken.shear_compression") == "FAIL");
    }
    SECTION("the tool 50 % faster") {
        const CompareResult r = compare("speed", {"tools[0].motion.frequency_Hz=19.5"});
        show(r);
        CHECK_FALSE(r.pass);
        CHECK(verdict(r, "tools.shank.work_on_soil") == "FAIL");
    }
    SECTION("the linear joints instead of Fig. 5's: the bed cannot tell, the rebound can") {
        const CompareResult r = compare("joints", {"contact.joints=linear"});
        show(r);
        CHECK_FALSE(r.pass);
        CHECK(verdict(r, "micro.rebound_restitution") == "FAIL");
    }
    SECTION("torques scaled by the length factor once instead of twice") {
        const CompareResult r = compare("torque", {}, [](const Scenario& s, World w) -> std::unique_ptr<Engine> {
            box2d::UnitScale scale = box2d::UnitScale::for_length(s.box2d.units_per_m, -0.5 * s.bin.depth_m);
            scale.torque_per_Nm = scale.length_per_m;
            return std::make_unique<box2d::Box2dEngine>(s, std::move(w), scale);
        });
        show(r);
        CHECK_FALSE(r.pass);
    }
}

TEST_CASE("soilbin compare --seeds exits 1 on a fail, 2 on too few members", "[compare][ensemble][cli]") {
    const std::string out = (fs::temp_directory_path() / "soilbin-compare-seeds-cli").string();
    const auto fail = testing::run_soilbin(
        "compare scenarios/tests/compare-bin.toml --seeds 2 --quiet --no-pictures --set run.duration_s=0.03 "
        "--set-box2d contact.cohesion_N=0 --out " +
        out);
    CHECK(fail.exit_code == 1);
    CHECK_THAT(fail.output, Catch::Contains("FAIL") && Catch::Contains("horizon"));
    const auto one = testing::run_soilbin("compare scenarios/tests/compare-bin.toml --seeds 1 --quiet --out " + out);
    CHECK(one.exit_code == 2);
    CHECK_THAT(one.output, Catch::Contains("at least 2"));
    const auto alone =
        testing::run_soilbin("compare scenarios/tests/compare-bin.toml --box2d-seeds 2 --quiet --out " + out);
    CHECK(alone.exit_code == 2);
}
