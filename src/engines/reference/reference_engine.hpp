#pragma once
// The reference DEM kernel: double precision, Verlet neighbour list over a cell
// grid, the shared bond law, and the semi-implicit Euler update
// (v += dt F / m, then x += dt v) with each disc's own dashpot terms implicit
// (bonds/implicit_damping.hpp).
#include <vector>

#include "bonds/contact_law.hpp"
#include "engines/common/disc_loads.hpp"
#include "engines/engine.hpp"
#include "engines/reference/neighbour_list.hpp"

namespace soilbin::reference {

class ReferenceEngine final : public Engine {
public:
    ReferenceEngine(const Scenario& scenario, World world);

    std::string_view name() const override { return "reference"; }
    void step() override;
    World& world() override { return world_; }
    const World& world() const override { return world_; }
    nlohmann::json details() const override;

    // Settling controls (simulation/prepare_packing.cpp): viscous damping to
    // ground, tools held at their starting pose, and gravity.
    void set_global_damping_per_s(double gamma_per_s) { global_damping_per_s_ = gamma_per_s; }
    void set_tools_frozen(bool frozen) { tools_frozen_ = frozen; }
    void set_gravity_m_per_s2(double g) { gravity_m_per_s2_ = g; }
    // One friction angle for every contact (discs, walls, tools) while settling;
    // restore_friction() goes back to the scenario's angles.
    void set_uniform_friction_deg(double friction_deg);
    void restore_friction();

    // The special cycle (section 2.3): joins every pair that overlaps by more
    // than `min_overlap_m`; returns the number of bonds installed.
    std::size_t install_bonds(double min_overlap_m = 0.0);
    // Largest disc-disc overlap right now, m.
    double max_overlap_m();
    // Hands the world over (the engine must not be stepped afterwards).
    World take_world() { return std::move(world_); }

private:
    void add_pair_loads();
    void add_wall_loads();
    void add_tool_loads();
    void integrate();
    void link_bonds_to_pairs();

    const Scenario& scenario_;
    World world_;
    bonds::LawParams soil_, wall_;
    std::vector<bonds::LawParams> tool_law_;
    double dt_s_;
    double gravity_m_per_s2_;
    double global_damping_per_s_;
    bool implicit_damping_;
    bool tools_frozen_ = false;
    NeighbourList list_;
    DiscLoads loads_;
    // Tangential spring history of disc-wall and disc-tool contacts, [surface][disc].
    std::vector<std::vector<double>> wall_es_, tool_es_;
};

}  // namespace soilbin::reference
