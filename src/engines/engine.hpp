#pragma once
// What every engine offers the simulation loop: step the shared World by one
// time step. Engines differ only in how they find contacts and integrate; the
// contact and bond law is the same code (bonds/).
#include <memory>
#include <string_view>

#include <nlohmann/json.hpp>

#include "scenario/scenario.hpp"
#include "state/world.hpp"

namespace soilbin {

class Engine {
public:
    virtual ~Engine() = default;
    virtual std::string_view name() const = 0;
    // Advances world() by one dt: forces at the current state, then the
    // semi-implicit Euler update, then the tools to their next pose.
    virtual void step() = 0;
    virtual World& world() = 0;
    virtual const World& world() const = 0;
    // Whether the next steps leave each disc's load in world().discs (fx_N,
    // fy_N, torque_Nm, of that step): on until told otherwise. A run asks for
    // them only on the steps it samples; an engine may then skip writing them
    // on the others, where they keep the values of the last step that did.
    virtual void keep_disc_loads(bool keep) { (void)keep; }
    // Engine-specific facts for summary.json (e.g. neighbour-list rebuilds).
    virtual nlohmann::json details() const { return nlohmann::json::object(); }
};

// The engines this build knows: "reference" (the fast DEM kernel), "plain"
// (the same model written plainly, the same bits on one thread) and "box2d".
std::unique_ptr<Engine> make_engine(std::string_view engine_name, const Scenario& scenario, World world);

}  // namespace soilbin
