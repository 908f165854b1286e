#pragma once
// A sweep's plan: the Cartesian grid of the varied keys, times the seeds,
// each point an ordinary run of the scenario with its own --set overrides.
// The plan is made and checked in full before anything runs, so that a typo
// in the 40th value is found before the first point has settled.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace soilbin::sweep {

// One --vary KEY=V1,V2,...: a scenario key and its values, as --set takes them.
struct Axis {
    std::string key;
    std::vector<std::string> values;
};

// One run: its place in the grid and the overrides that make it.
struct Point {
    std::size_t index = 0;       // in the plan's order: the first axis slowest, seeds innermost
    std::size_t grid_point = 0;  // the same settings but for the seed share it
    std::string id;              // its folder's name under points/
    std::vector<std::pair<std::string, std::string>> settings;  // the varied keys' values, run.seed last
    std::string settings_text() const;                          // "contact.dc=0.005, run.seed=2"
};

struct PlanRequest {
    std::filesystem::path scenario;
    std::vector<std::string> vary;  // "KEY=V1,V2,..."
    int seeds = 1;                  // run.seed = 1..seeds, unless run.seed is varied
    bool seeds_given = false;
    std::vector<std::string> sets;  // --set KEY=VALUE, the same for every point
    bool allow_large = false;       // --yes: more than kLargeGrid points
    // The points validated: all of them, or only this one (a point run alone, by --point).
    std::optional<std::size_t> only_point;
};

// Past this many points a sweep needs --yes: at a minute a paper run, a week.
constexpr std::size_t kLargeGrid = 10000;

struct Plan {
    PlanRequest request;
    std::vector<Axis> axes;  // run.seed last
    std::vector<Point> points;
    std::size_t grid_points = 0;

    // Every override of point p: the fixed --set ones, then its settings.
    std::vector<std::string> overrides(const Point& p) const;
    // What makes two sweeps the same sweep: scenario, sets, axes (for an --out that holds one).
    nlohmann::json identity() const;
};

// "KEY=V1,V2,..." split at the commas outside brackets and quotes, so that
// a list value ("packing.fractions=[0.5,0.5],[0.05,0.95]") stays whole.
Axis parse_axis(const std::string& vary);

// The plan, every problem found listed in one std::invalid_argument: a
// malformed --vary, an empty list, a key varied twice, seeds below 1, a grid
// over kLargeGrid without allow_large, and every point the scenario loader
// refuses (each value validated as --set would, in the point's company).
Plan make_plan(const PlanRequest& request);

}  // namespace soilbin::sweep
