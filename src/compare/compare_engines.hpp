#pragma once
// `soilbin compare`: one prepared bed (the same packing and the same bonds),
// run on the reference kernel and on the Box2D hybrid, and every metric of the
// two runs set side by side with its tolerance (docs/box2d-engine.md).
#include <filesystem>
#include <functional>
#include <memory>

#include <nlohmann/json.hpp>

#include "engines/engine.hpp"
#include "scenario/scenario.hpp"

namespace soilbin {

using EngineFactory = std::function<std::unique_ptr<Engine>(const Scenario&, World)>;

struct CompareOptions {
    std::filesystem::path out_dir;  // gets reference/, box2d/, compare.json, compare.md
    int threads = 1;
    bool show_progress = true;
    // Saved as each run's scenario.toml (needed to redraw its pictures).
    std::string reference_scenario_toml, box2d_scenario_toml;
    bool pictures = false;  // draw both runs and show them side by side in compare.md
};

struct CompareResult {
    nlohmann::json report;  // what compare.json holds
    bool pass = false;      // every metric within its tolerance
};

// The hybrid on the prepared bed, with its own scenario's tool motions (the
// shapes made the packing), from `box2d_factory` or else make_engine.
std::unique_ptr<Engine> box2d_engine_for(const Scenario& box2d_scenario, World bed, const EngineFactory& box2d_factory);

// The bed is prepared from `reference_scenario`; the box2d run uses
// `box2d_scenario` (normally the same; a test may break a copy of it) and
// `box2d_factory` (normally make_engine("box2d", ...)).
CompareResult compare_engines(const Scenario& reference_scenario, const Scenario& box2d_scenario,
                              const CompareOptions& options, const EngineFactory& box2d_factory = {});

}  // namespace soilbin
