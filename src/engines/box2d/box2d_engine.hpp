#pragma once
// The hybrid engine: Box2D holds the disc bodies, the kinematic tool bodies
// and the static bin walls, finds the contacts (its broad phase, for disc
// pairs; its contacts, for walls and tools) and integrates; its own contact
// response is switched off, and the shared bond layer (bonds/, through
// engines/common/disc_loads) supplies every force (docs/box2d-engine.md).
//
// The bond layer runs on the OpenMP threads: each listed pair through the law
// into its own slot, then each disc sums its slots in one fixed order, so a
// run gives the same bits on any number of threads.
#include <box2d/box2d.h>

#include <memory>
#include <vector>

#include "engines/box2d/broadphase_pairs.hpp"
#include "engines/box2d/disc_pair_list.hpp"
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
    void keep_disc_loads(bool keep) override { keeps_disc_loads_ = keep; }
    nlohmann::json details() const override;
    // Box2D steps the run alone: beds are prepared on the DEM engines, and
    // any controls but the scenario's own are refused (std::logic_error).
    void set_controls(const StepControls& controls) override;
    std::vector<PairSpring> pair_springs() const override;
    World take_world() override;

    // The disc pairs the bond layer evaluates, and the broad phase that found them (for tests).
    const DiscPairList& disc_pairs() const { return pairs_; }
    const BroadphasePairs& broadphase() const { return broadphase_; }

private:
    // Wall and tool contacts are stamped with the step that last advanced
    // them: one not advanced on the previous step belongs to a contact that
    // ended (or whose Box2D contact was destroyed), and starts again from 0.
    struct History {
        double es_N = 0.0;
        std::int64_t step = -2;
    };
    double& history(History& h);

    // What the law gave one listed pair this step.
    struct PairOutcome {
        double nx, ny, fn_N, fs_N, cn_Ns_per_m, cs_Ns_per_m;
        std::uint8_t acts;
        bonds::FailureMode failed;
    };

    class Listener;
    void create_bodies();
    void join_discs_in_one_island();
    void list_pairs();
    void evaluate_pairs(std::size_t& touching, bool& any_failed);
    void sum_pair_loads(std::size_t k);
    void record_failures();
    void add_rigid_contacts();
    void apply_loads(std::size_t k);
    void steer_tools();
    void sync_disc(std::size_t k);
    void refresh_pairs();
    std::int32_t bond_between(std::int32_t i, std::int32_t j) const;

    const Scenario& scenario_;
    World world_;
    UnitScale scale_;
    ContactLaws laws_;  // disc-disc, disc-wall and disc-tool
    double dt_s_;
    bool implicit_damping_;
    bool keeps_disc_loads_ = true;
    DiscLoads loads_;

    std::unique_ptr<Listener> listener_;
    BroadphasePairs broadphase_;
    std::unique_ptr<b2World> b2world_;
    std::vector<b2Body*> disc_bodies_, tool_bodies_;

    std::vector<std::vector<std::int32_t>> bonds_of_disc_;  // bond indices touching each disc
    DiscPairList pairs_;
    std::vector<PairOutcome> outcomes_;                              // by listed pair
    std::vector<std::uint8_t> keep_pair_;                            // by listed pair, at the refresh
    std::vector<std::vector<History>> wall_history_, tool_history_;  // [surface][disc]
    // This step's disc-wall and disc-tool contacts; surface: a wall, or kWallCount + a tool.
    struct RigidContact {
        std::uint32_t disc, surface;
        auto operator<=>(const RigidContact&) const = default;
    };
    std::vector<RigidContact> rigid_contacts_;

    double box2d_time_s_ = 0.0, bond_layer_time_s_ = 0.0;
    std::size_t contacts_listed_ = 0;
};

}  // namespace soilbin::box2d
