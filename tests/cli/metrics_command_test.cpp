// `soilbin metrics RESULTS_DIR`: recomputing a run's failure metrics and
// fabric from its saved files gives back what the run wrote, and the other
// keys of summary.json survive; a folder without the files is refused by name.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

using soilbin::testing::read_text;
using soilbin::testing::run_soilbin;
namespace fs = std::filesystem;

namespace {

// Its own folder: ctest runs the test cases in parallel processes.
const fs::path scratch = fs::temp_directory_path() / "soilbin-metrics-command-test";

// The recomputed metrics read the particle files, written with 10 significant
// digits, where the run used the World's doubles: numbers agree to ~1e-9
// relative (1e-7 allowed); counts, names and nulls exactly. `margin` is for
// values that are sums of terms that cancel (the fabric tensor's xy, ~1e-4 of
// unit vectors' products, moves by ~1e-11 with the positions' last digit).
void check_same(const nlohmann::json& got, const nlohmann::json& want, const std::string& where,
                double margin = 1e-12) {
    INFO(where);
    if (want.is_number_float() || (want.is_number() && got.is_number_float())) {
        REQUIRE(got.is_number());
        CHECK(got.get<double>() == Approx(want.get<double>()).epsilon(1e-7).margin(margin));
    } else if (want.is_object()) {
        REQUIRE(got.is_object());
        CHECK(got.size() == want.size());
        for (const auto& [key, value] : want.items()) {
            REQUIRE(got.contains(key));
            check_same(got[key], value, where + "." + key, margin);
        }
    } else if (want.is_array()) {
        REQUIRE(got.is_array());
        REQUIRE(got.size() == want.size());
        for (std::size_t k = 0; k < want.size(); ++k)
            check_same(got[k], want[k], where + "[" + std::to_string(k) + "]", margin);
    } else {
        CHECK(got == want);
    }
}

}  // namespace

TEST_CASE("metrics recomputed from a small-bin run equal those the run wrote, the rest of summary.json kept",
          "[cli][metrics]") {
    const fs::path out = scratch / "small-bin";
    fs::remove_all(out);
    const auto r = run_soilbin(
        "run scenarios/tests/small-bin.toml --quiet --no-pictures --set run.duration_s=0.1 --out " + out.string());
    REQUIRE(r.exit_code == 0);
    const nlohmann::json written = nlohmann::json::parse(read_text((out / "summary.json").string()));
    REQUIRE(written["metrics"]["failure_zones"][0]["area_m2"].get<double>() > 0.0);  // something to compare
    // The fabric at t = 0 is of every bond installed, the final one of those left intact.
    const nlohmann::json& fabric = written["fabric"];
    CHECK(fabric["initial"]["bonds"] == written["bonds_initial"]);
    CHECK(fabric["final"]["bonds"] == written["bonds_intact"]);
    CHECK(fabric["initial"]["discs"] == written["elements"]);
    REQUIRE(written["bonds_intact"].get<int>() < written["bonds_initial"].get<int>());  // the fabrics differ
    CHECK(fabric["final"]["coordination_number"].get<double>() <
          fabric["initial"]["coordination_number"].get<double>());

    const auto again = run_soilbin("metrics " + out.string());
    REQUIRE(again.exit_code == 0);
    CHECK_THAT(again.output, Catch::Contains("zone_area_m2"));
    CHECK_THAT(again.output, Catch::Contains("mean_power_W"));
    CHECK_THAT(again.output, Catch::Contains("shank"));
    CHECK_THAT(again.output, Catch::Contains("undisturbed broken fraction"));
    CHECK_THAT(again.output, Catch::Contains("mean_abs_psi6"));
    const nlohmann::json rewritten = nlohmann::json::parse(read_text((out / "summary.json").string()));
    check_same(rewritten["metrics"], written["metrics"], "metrics");
    check_same(rewritten["fabric"], written["fabric"], "fabric", 1e-9);
    nlohmann::json rest = written, rest_after = rewritten;
    for (const char* recomputed : {"metrics", "fabric"}) {
        rest.erase(recomputed);
        rest_after.erase(recomputed);
    }
    CHECK(rest_after == rest);
    for (const auto& entry : fs::directory_iterator(out)) CHECK_THAT(entry.path().string(), !Catch::Contains(".tmp"));

    // The same folder drawn with the speed tints and the zones.
    const auto drawn = run_soilbin("render " + out.string() + " --colour-speed --failure-zones");
    CHECK(drawn.exit_code == 0);
    CHECK(fs::exists(out / "pictures" / "final.png"));
    const auto both = run_soilbin("render " + out.string() + " --colour-speed --colour-displacement");
    CHECK(both.exit_code == 2);
    CHECK_THAT(both.output, Catch::Contains("choose one"));
    fs::remove_all(out);
}

TEST_CASE("metrics on a folder without a run's files is refused, naming what is missing", "[cli][metrics]") {
    const fs::path dir = scratch / "not-a-run";
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(fs::path(SOILBIN_SOURCE_DIR) / "scenarios/tests/small-bin.toml", dir / "scenario.toml");
    const auto r = run_soilbin("metrics " + dir.string());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains((dir / "particles_final.csv").string()));
    CHECK_THAT(r.output, Catch::Contains((dir / "summary.json").string()));
    CHECK_FALSE(fs::exists(dir / "summary.json"));

    const auto none = run_soilbin("metrics " + (scratch / "no-such-run").string());
    CHECK(none.exit_code == 2);
    CHECK_THAT(none.output, Catch::Contains("no-such-run: no such results folder"));
    fs::remove_all(dir);
}
