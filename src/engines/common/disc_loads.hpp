#pragma once
// What every engine does with a contact once it has found it: evaluate the
// shared law (bonds/), add the result to both bodies' loads, and at the end of
// the step turn each disc's load into its velocity increment (with the
// per-disc implicit dashpot, bonds/implicit_damping.hpp). Engines differ only
// in how they find the contacts and how they integrate positions.
#include <vector>

#include "bonds/contact_law.hpp"
#include "bonds/implicit_damping.hpp"
#include "bonds/pair_kinematics.hpp"
#include "geometry/rigid_surfaces.hpp"
#include "state/world.hpp"

namespace soilbin {

class DiscLoads {
public:
    explicit DiscLoads(bool implicit_damping) : implicit_(implicit_damping) {}

    // Zeroes the discs' force and torque (kept in Discs for observers) and the dashpots.
    void begin_step(Discs& discs);
    // Gravity (in -y) and, while settling, viscous damping to ground.
    void add_body_loads(Discs& discs, double gravity_m_per_s2, double global_damping_per_s);

    // Disc i against disc j (bonded or not). Records a failure in `bonds` at
    // time_s. Returns true if the pair overlaps.
    bool add_disc_pair(const bonds::LawParams& law, Discs& discs, bonds::BondTable& bonds, std::int32_t i,
                       std::int32_t j, std::int32_t bond, double& es_N, double time_s, double dt_s);
    // Disc k against a rigid surface moving at v_body; returns the load on the disc.
    bonds::PairLoad add_rigid(const bonds::LawParams& law, Discs& discs, std::size_t k, const SurfaceContact& surface,
                              Vec2 v_body_m_per_s, double& es_N, double dt_s);
    // Disc k against tool `tool`: adds the reaction to the tool's force and moment.
    void add_tool_contact(const bonds::LawParams& law, Discs& discs, std::size_t k, Tool& tool,
                          const SurfaceContact& surface, double& es_N, double dt_s);

    bonds::VelocityIncrement increment(const Discs& discs, std::size_t k, double dt_s) const;

private:
    void add(Discs& d, std::size_t k, const bonds::ContactFrame& frame, const bonds::PairForce& f, Vec2 force_N,
             double torque_Nm, double lever_m);

    bool implicit_;
    std::vector<bonds::DampingMatrix> damping_;
};

// The law between a disc and each tool (the tool's friction, no cohesion).
std::vector<bonds::LawParams> tool_laws(const Scenario& scenario, const std::vector<Tool>& tools);

// Gives each tool the velocity of the step that starts at world.time_s.
void start_tool_velocities(World& world, double dt_s);

// Clears each tool's force and moment before a step's contacts are added.
void clear_tool_loads(World& world);

// Moves the tools to their pose at the end of the step (the motion is exact,
// not integrated), books the work done on the soil and the peak forces, and
// advances the clock; frozen tools (settling) stay and the clock stands.
void advance_tools_and_clock(World& world, double dt_s, bool tools_frozen);

}  // namespace soilbin
