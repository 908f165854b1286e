#pragma once
// The hybrid engine: Box2D holds the disc bodies, the kinematic tool bodies
// and the static bin walls, finds the contacts and integrates; its own contact
// response is switched off, and the shared bond layer (bonds/, through
// engines/common/disc_loads) supplies every force (docs/box2d-engine.md).
#include <box2d/box2d.h>

#include <memory>
#include <unordered_map>
#include <vector>

#include "engines/box2d/unit_scale.hpp"
#include "engines/common/disc_loads.hpp"
#include "engines/engine.hpp"

namespace soilbin::box2d {

class Box2dEngine final : public Engine {
public:
    Box2dEngine(const Scenario& scenario, World world);
    // With an explicit unit conversion (tests break it on purpose).
    Box2dEngine(const Scenario& scenario, World world, const UnitScale& scale);
    ~Box2dEngine() override;

    std::string_view name() const override { return "box2d"; }
    void step() override;
    World& world() override { return world_; }
    const World& world() const override { return world_; }
    nlohmann::json details() const override;
    // Box2D steps the run alone: beds are prepared on the DEM engines, and
    // any controls but the scenario's own are refused (std::logic_error).
    void set_controls(const StepControls& controls) override;
    std::vector<PairSpring> pair_springs() const override;
    World take_world() override;

private:
    // Contact histories are stamped with the step that last advanced them: a
    // history not advanced on the previous step belongs to a contact that
    // ended (or whose Box2D contact was destroyed), and starts again from 0.
    struct History {
        double es_N = 0.0;
        std::int64_t step = -2;
    };
    double& history(History& h);

    class Listener;
    void create_bodies();
    void add_bond_loads();
    void add_contact_loads();
    void apply_loads();
    void sync_discs();
    std::int32_t bond_between(std::int32_t i, std::int32_t j) const;

    const Scenario& scenario_;
    World world_;
    UnitScale scale_;
    ContactLaws laws_;  // disc-disc, disc-wall and disc-tool
    double dt_s_;
    DiscLoads loads_;

    std::unique_ptr<Listener> listener_;
    std::unique_ptr<b2World> b2world_;
    std::vector<b2Body*> disc_bodies_, tool_bodies_;

    std::vector<std::vector<std::int32_t>> bonds_of_disc_;           // bond indices touching each disc
    std::vector<History> bond_history_;                              // e_s of each bonded pair, intact or broken
    std::vector<std::int64_t> bond_evaluated_step_;                  // bonds already done in this step's bond pass
    std::unordered_map<std::uint64_t, History> contact_history_;     // pairs never bonded, keyed i * N + j
    std::vector<std::vector<History>> wall_history_, tool_history_;  // [surface][disc]
    std::vector<std::vector<std::int64_t>> tool_seen_step_;          // one contact per disc and tool

    double box2d_time_s_ = 0.0, bond_layer_time_s_ = 0.0;
    std::size_t contacts_listed_ = 0;
};

}  // namespace soilbin::box2d
