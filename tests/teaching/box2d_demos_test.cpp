// Every teaching demo runs on the Box2D hybrid too, and its figures land
// where its tutorial page says they do next to the reference kernel's
// (docs/tutorials/, "On the Box2D hybrid"): the bond demos to a step or two
// (float positions), the beam and the pull test to a few per cent, the blade
// and the shank within the scatter of one draw of a cracking bed.
#include <catch2/catch.hpp>

#include <cmath>

#include "teaching/teaching_runs.hpp"

using namespace soilbin;

namespace {

struct Pair {
    nlohmann::json reference, box2d;
};

Pair both_engines(const std::string& demo) {
    const Scenario s = testing::teaching_scenario(demo + ".toml");
    return {testing::read_summary(testing::run_demo(s, demo + "-reference")),
            testing::read_summary(testing::run_demo(s, demo + "-box2d", "box2d"))};
}

double broken(const nlohmann::json& summary) {
    double total = 0.0;
    for (const auto& [mode, count] : summary["bonds_broken"].items()) total += count.get<double>();
    return total;
}

constexpr double dt = 4.0e-5;  // Table 2, every demo

}  // namespace

TEST_CASE("the bond demos break the same bond in the same mode on the hybrid, within two steps", "[teaching][box2d]") {
    for (const char* demo : {"01-bond-in-tension", "02-bond-in-shear-compression", "02-bond-in-shear-tension"}) {
        INFO(demo);
        const Pair p = both_engines(demo);
        CHECK(p.box2d["bonds_broken"] == p.reference["bonds_broken"]);
        CHECK(p.box2d["first_failure_time_s"].get<double>() ==
              Approx(p.reference["first_failure_time_s"].get<double>()).margin(2.5 * dt));
    }
}

TEST_CASE("the beam and the pull test give the reference's stiffness and strength on the hybrid", "[teaching][box2d]") {
    const Pair beam = both_engines("03-beam-in-bending");
    CHECK(beam.box2d["first_failure_time_s"].get<double>() ==
          Approx(beam.reference["first_failure_time_s"].get<double>()).margin(2.5 * dt));
    const auto loader_peak = [](const nlohmann::json& s) { return s["tools"][2]["peak_force_N"].get<double>(); };
    CHECK(loader_peak(beam.box2d) == Approx(loader_peak(beam.reference)).epsilon(0.02));
    const Pair pull = both_engines("06-pull-test");
    CHECK(pull.box2d["lab"]["tensile_strength_Pa"].get<double>() ==
          Approx(pull.reference["lab"]["tensile_strength_Pa"].get<double>()).epsilon(0.02));
    CHECK(pull.box2d["lab"]["modulus_Pa"].get<double>() ==
          Approx(pull.reference["lab"]["modulus_Pa"].get<double>()).epsilon(0.05));
}

TEST_CASE("the blade and the shank crack their beds on the hybrid as on the reference, within one draw's scatter",
          "[teaching][box2d][slow]") {
    for (const char* demo : {"04-blade-cutting", "05-subsoiler-shank"}) {
        INFO(demo);
        const Pair p = both_engines(demo);
        CHECK(broken(p.box2d) == Approx(broken(p.reference)).epsilon(0.25));
        CHECK(p.box2d["first_failure_time_s"].get<double>() ==
              Approx(p.reference["first_failure_time_s"].get<double>()).margin(2.5 * dt));
        const auto work = [](const nlohmann::json& s) { return s["tools"][0]["work_on_soil_J"].get<double>(); };
        CHECK(work(p.box2d) == Approx(work(p.reference)).epsilon(0.25));
    }
}
