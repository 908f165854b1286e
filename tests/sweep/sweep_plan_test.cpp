// The plan of a sweep: how --vary is read, the grid's order, and every bad
// input found at once, before anything runs.
#include <catch2/catch.hpp>

#include <set>
#include <stdexcept>
#include <string>

#include "sweep/sweep_plan.hpp"

using namespace soilbin::sweep;

namespace {
const std::string small_bin = std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/small-bin.toml";

PlanRequest request_for(std::vector<std::string> vary, int seeds = 1) {
    PlanRequest r;
    r.scenario = small_bin;
    r.vary = std::move(vary);
    r.seeds = seeds;
    r.seeds_given = seeds != 1;
    r.sets = {"run.duration_s=0.02"};
    return r;
}

std::string refusal(const PlanRequest& r) {
    try {
        make_plan(r);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("the values of --vary split at the commas outside brackets and quotes", "[sweep]") {
    const Axis dc = parse_axis("contact.dc=0.001, 0.003,0.05");
    CHECK(dc.key == "contact.dc");
    CHECK(dc.values == std::vector<std::string>{"0.001", "0.003", "0.05"});
    const Axis mix = parse_axis("packing.fractions=[0.5,0.5],[0.05,0.95]");
    CHECK(mix.values == std::vector<std::string>{"[0.5,0.5]", "[0.05,0.95]"});
    const Axis names = parse_axis("name=\"a,b\",c");
    CHECK(names.values == std::vector<std::string>{"\"a,b\"", "c"});
    CHECK_THROWS_WITH(parse_axis("contact.dc"), Catch::Contains("expected KEY=V1,V2"));
    CHECK_THROWS_WITH(parse_axis("contact.dc="), Catch::Contains("an empty list"));
    CHECK_THROWS_WITH(parse_axis("contact.dc=0.1,,0.2"), Catch::Contains("an empty value"));
}

TEST_CASE("the grid runs the first varied key slowest and the seeds innermost", "[sweep]") {
    const Plan plan = make_plan(request_for({"contact.dc=0.003,0.005", "run.duration_s=0.01,0.02"}, 2));
    REQUIRE(plan.points.size() == 8);
    CHECK(plan.grid_points == 4);
    using Settings = std::vector<std::pair<std::string, std::string>>;
    CHECK(plan.points[0].settings == Settings{{"contact.dc", "0.003"}, {"run.duration_s", "0.01"}, {"run.seed", "1"}});
    CHECK(plan.points[1].settings == Settings{{"contact.dc", "0.003"}, {"run.duration_s", "0.01"}, {"run.seed", "2"}});
    CHECK(plan.points[2].settings == Settings{{"contact.dc", "0.003"}, {"run.duration_s", "0.02"}, {"run.seed", "1"}});
    CHECK(plan.points[7].settings == Settings{{"contact.dc", "0.005"}, {"run.duration_s", "0.02"}, {"run.seed", "2"}});
    std::set<std::string> ids;
    for (const Point& p : plan.points) {
        CHECK(p.grid_point == p.index / 2);
        ids.insert(p.id);
    }
    CHECK(ids.size() == 8);
    CHECK(plan.points[7].id == "7_contact.dc=0.005_run.duration_s=0.02_run.seed=2");
    // The fixed --set overrides first, then the point's: the point's win.
    CHECK(plan.overrides(plan.points[7]) ==
          std::vector<std::string>{"run.duration_s=0.02", "contact.dc=0.005", "run.duration_s=0.02", "run.seed=2"});
}

TEST_CASE("seeds given by --vary run.seed are the innermost axis", "[sweep]") {
    const Plan plan = make_plan(request_for({"run.seed=3,5", "contact.dc=0.003,0.005"}));
    REQUIRE(plan.points.size() == 4);
    CHECK(plan.grid_points == 2);
    CHECK(plan.axes.back().key == "run.seed");
    CHECK(plan.points[1].settings.back() == std::pair<std::string, std::string>{"run.seed", "5"});
}

TEST_CASE("a sweep lists every problem of its input at once", "[sweep]") {
    const std::string all = refusal(request_for({"contact.nope=1,2", "contact.dc=0.003,1.5", "bin.width_m="}));
    CHECK_THAT(all, Catch::Contains("nothing run"));
    CHECK_THAT(all, Catch::Contains("bin.width_m: an empty list"));
    // A grid with an empty axis cannot be checked point by point; without it both other problems show.
    const std::string points = refusal(request_for({"contact.nope=1,2", "contact.dc=0.003,1.5"}));
    CHECK_THAT(points, Catch::Contains("contact.nope"));
    CHECK_THAT(points, Catch::Contains("contact.dc"));
    CHECK_THAT(points, Catch::Contains("contact.dc=1.5"));  // the point that gave it
    CHECK_THAT(refusal(request_for({"contact.dc=0.1", "contact.dc=0.2"})), Catch::Contains("varied twice"));
    CHECK_THAT(refusal(request_for({"run.seed=1,2"}, 3)), Catch::Contains("give one"));
    CHECK_THAT(refusal(request_for({"contact.dc=0.003,0.005"}, 5001)), Catch::Contains("give --yes"));
    CHECK_THAT(refusal(request_for({}, 0)), Catch::Contains("--seeds 0"));
}
