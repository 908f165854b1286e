#pragma once
// What every engine offers the simulation loop: step the shared World by one
// time step. Engines differ only in how they find contacts and integrate; the
// contact and bond law is the same code (bonds/).
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "engines/common/close_pairs.hpp"
#include "engines/common/contact_history.hpp"
#include "scenario/scenario.hpp"
#include "state/world.hpp"

namespace soilbin {

// How the steps run where they differ from the scenario's run: the bed's
// preparation (simulation/prepare_packing.cpp) grows, relaxes and settles it
// under other gravity, damping to ground and friction, with the tools held.
struct StepControls {
    double gravity_m_per_s2 = 9.81;
    double global_damping_per_s = 0.0;           // viscous damping to ground, 1/s
    bool tools_frozen = false;                   // tools stay at their pose, and the clock stands
    std::optional<double> uniform_friction_deg;  // one friction angle for every contact (discs, walls, tools)
    // The scenario's own: its run's gravity and damping, moving tools, its friction angles.
    static StepControls of_run(const Scenario& scenario) {
        StepControls c;
        c.gravity_m_per_s2 = scenario.run.gravity_m_per_s2;
        c.global_damping_per_s = scenario.run.global_damping_per_s;
        return c;
    }
};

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

    // What the bed's preparation needs of an engine: other controls for the
    // steps from now on (the scenario's own until told), the springs its
    // contacts hold (so that bonds installed on them keep theirs:
    // install_bonds, engines/common/close_pairs.hpp), and the World handed
    // back with each bond's spring written into the bond table (the engine is
    // not stepped afterwards).
    virtual void set_controls(const StepControls& controls) = 0;
    virtual std::vector<PairSpring> pair_springs() const = 0;
    virtual World take_world() = 0;

    // What a checkpoint needs of an engine beyond the World
    // (checkpoint/run_checkpoint.hpp): its contacts' springs, or nothing where
    // the engine cannot hand them over (Box2D keeps its own state).
    virtual std::optional<ContactHistory> contact_history() const { return std::nullopt; }
    // Takes them back, on an engine made from the checkpoint's World, before its first step.
    virtual void restore_contact_history(const ContactHistory& history) {
        (void)history;
        throw std::logic_error(std::string(name()) + " engine: no contact history to restore");
    }
};

// The engines this build knows: "reference" (the fast DEM kernel), "plain"
// (the same model written plainly, the same bits on one thread) and "box2d".
std::unique_ptr<Engine> make_engine(std::string_view engine_name, const Scenario& scenario, World world);

}  // namespace soilbin
