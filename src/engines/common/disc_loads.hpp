#pragma once
// What every engine does with a contact once it has found it: evaluate the
// shared law (bonds/), add the result to both bodies' loads, and at the end of
// the step turn each disc's load into its velocity increment (with the
// per-disc implicit dashpot, bonds/implicit_damping.hpp). Engines differ only
// in how they find the contacts and how they integrate positions.
#include <optional>
#include <vector>

#include "bonds/contact_law.hpp"
#include "bonds/implicit_damping.hpp"
#include "bonds/pair_kinematics.hpp"
#include "bonds/pair_side_load.hpp"
#include "geometry/rigid_surfaces.hpp"
#include "state/world.hpp"

namespace soilbin {

// One disc's running load during a step: net force, torque, and the matrix of
// its own dashpot terms (used by the implicit scheme).
struct LoadSum {
    double fx_N = 0.0, fy_N = 0.0, torque_Nm = 0.0;
    bonds::DampingMatrix damping;
};

// Gravity (in -y) and, while settling, viscous damping to ground at gamma_per_s.
inline void add_body_load(LoadSum& s, double m_kg, double inertia_kgm2, Vec2 v_m_per_s, double w_rad_per_s,
                          double gravity_m_per_s2, double gamma_per_s) {
    s.fy_N -= m_kg * gravity_m_per_s2;
    if (gamma_per_s > 0.0) {
        const double c = gamma_per_s * m_kg;
        s.fx_N -= c * v_m_per_s.x;
        s.fy_N -= c * v_m_per_s.y;
        s.torque_Nm -= gamma_per_s * inertia_kgm2 * w_rad_per_s;
        s.damping.xx += c;
        s.damping.yy += c;
        s.damping.ww += gamma_per_s * inertia_kgm2;
    }
}

// What the law gives for one contact: its frame and the scalar forces.
struct ContactOutcome {
    bonds::ContactFrame frame;
    bonds::PairForce force;
    bool touching = false;  // overlap > 0
};

// A rigid contact's outcome (a wall or a tool as body j) into disc i's sum.
inline void add_rigid_outcome(LoadSum& s, bool implicit, const ContactOutcome& c, double r_m) {
    bonds::add_pair_side(s, c.frame.n.x, c.frame.n.y, c.force.fn_N, c.force.fs_N, c.force.cn_Ns_per_m,
                         c.force.cs_Ns_per_m, r_m, false, implicit);
}

// A disc pair's outcome into both discs' sums.
inline void add_pair_load(LoadSum& si, LoadSum& sj, bool implicit, const ContactOutcome& c, double ri_m, double rj_m) {
    const Vec2 n = c.frame.n;
    const bonds::PairForce& f = c.force;
    bonds::add_pair_side(si, n.x, n.y, f.fn_N, f.fs_N, f.cn_Ns_per_m, f.cs_Ns_per_m, ri_m, false, implicit);
    bonds::add_pair_side(sj, n.x, n.y, f.fn_N, f.fs_N, f.cn_Ns_per_m, f.cs_Ns_per_m, rj_m, true, implicit);
}

// Whether a disc pair (centres dist_sq_m2 apart, squared) has a force this
// step: bonded, or close enough to touch. One that has not gets none, and its
// history is cleared. (No branch inside, so that loops over many pairs can
// use it and still run several pairs at once.)
inline bool pair_acts(bool intact, double dist_sq_m2, double sum_radii_m) {
    return intact | (dist_sq_m2 < sum_radii_m * sum_radii_m);
}

// Disc i against disc j, bonded (intact) or not; `intact` turns false and
// force.failed names the mode on the step the bond breaks. Empty when the
// pair is apart and unbonded (its history is then cleared).
inline bool evaluate_disc_pair(const bonds::LawParams& law, const Discs& d, std::int32_t i, std::int32_t j,
                               bool& intact, double& es_N, double dt_s, ContactOutcome& out) {
    const double dx = d.x_m[j] - d.x_m[i], dy = d.y_m[j] - d.y_m[i];
    const double dist_sq = dx * dx + dy * dy;
    if (!pair_acts(intact, dist_sq, d.r_m[i] + d.r_m[j])) {
        es_N = 0.0;
        return false;
    }
    const bonds::DiscPairKinematics k =
        bonds::disc_disc_kinematics(d.position(i), d.position(j), d.velocity(i), d.velocity(j), d.w_rad_per_s[i],
                                    d.w_rad_per_s[j], d.r_m[i], d.r_m[j], std::sqrt(dist_sq));
    out.frame = k.frame;
    out.force = bonds::pair_force(law, k.kin, dt_s, es_N, intact);
    out.touching = k.kin.delta_m > 0.0;
    return true;
}

// Disc k (velocity v, spin w, radius r) against a rigid surface moving at v_body (eqs. 2, 4, 10).
inline ContactOutcome evaluate_rigid_contact(const bonds::LawParams& law, Vec2 v_m_per_s, double w_rad_per_s,
                                             double r_m, const SurfaceContact& surface, Vec2 v_body_m_per_s,
                                             double& es_N, double dt_s) {
    ContactOutcome out;
    const bonds::PairKinematics kin =
        bonds::disc_rigid_kinematics(surface.n, v_m_per_s, w_rad_per_s, r_m, surface.gap_m, v_body_m_per_s, out.frame);
    out.force = bonds::frictional_contact(law, kin, dt_s, es_N);
    out.touching = kin.delta_m > 0.0;
    return out;
}

// The reaction of a disc-tool contact on the tool: its force and its moment
// about the tool's nominal origin shifted by offset_m (it acts at the contact point).
struct ToolReaction {
    Vec2 force_N{};
    double moment_Nm = 0.0;
};
inline ToolReaction tool_reaction(Vec2 disc_centre_m, double r_m, const SurfaceContact& surface,
                                  const ContactOutcome& c, Vec2 tool_offset_m) {
    Vec2 on_disc{};
    bonds::force_on_first(c.frame.n.x, c.frame.n.y, c.force.fn_N, c.force.fs_N, on_disc.x, on_disc.y);
    const Vec2 on_tool = -1.0 * on_disc;
    const Vec2 contact_point = disc_centre_m + r_m * surface.n;
    return {on_tool, cross(contact_point - tool_offset_m, on_tool)};
}

class DiscLoads {
public:
    explicit DiscLoads(bool implicit_damping) : implicit_(implicit_damping) {}

    // Zeroes every disc's load sum for a new step.
    void begin_step(const Discs& discs);
    // Gravity (in -y) and, while settling, viscous damping to ground.
    void add_body_loads(const Discs& discs, double gravity_m_per_s2, double global_damping_per_s);

    // Disc i against disc j (bonded or not). Records a failure in `bonds` at
    // time_s. Returns true if the pair overlaps.
    bool add_disc_pair(const bonds::LawParams& law, const Discs& discs, bonds::BondTable& bonds, std::int32_t i,
                       std::int32_t j, std::int32_t bond, double& es_N, double time_s, double dt_s);
    // Disc k against a rigid surface moving at v_body; returns what the law gave.
    ContactOutcome add_rigid(const bonds::LawParams& law, const Discs& discs, std::size_t k,
                             const SurfaceContact& surface, Vec2 v_body_m_per_s, double& es_N, double dt_s);
    // Disc k against tool `tool`: adds the reaction to the tool's force and moment.
    void add_tool_contact(const bonds::LawParams& law, const Discs& discs, std::size_t k, Tool& tool,
                          const SurfaceContact& surface, double& es_N, double dt_s);

    // Disc k's running sum, for an engine that sums its pairs itself.
    LoadSum& sum(std::size_t k) { return sums_[k]; }
    const LoadSum& sum(std::size_t k) const { return sums_[k]; }

    // Copies the step's net force and torque into Discs, for observers.
    void publish(Discs& discs) const;
    bonds::VelocityIncrement increment(const Discs& discs, std::size_t k, double dt_s) const;

private:
    bool implicit_;
    std::vector<LoadSum> sums_;
};

// The laws of every contact: disc-disc, disc-wall and disc-tool (each tool's
// own friction, no cohesion), with the scenario's friction angles or, while a
// bed is prepared, one for all.
struct ContactLaws {
    bonds::LawParams soil, wall;
    std::vector<bonds::LawParams> tools;
};
ContactLaws contact_laws(const Scenario& scenario, const std::vector<Tool>& tools,
                         std::optional<double> uniform_friction_deg = std::nullopt);

// The velocity increment of disc k over dt_s from its load (bonds/implicit_damping.hpp).
inline bonds::VelocityIncrement velocity_increment(const Discs& d, std::size_t k, const LoadSum& s, double dt_s) {
    return bonds::implicit_increment(d.m_kg[k], d.inertia_kgm2[k], s.damping, s.fx_N, s.fy_N, s.torque_Nm, dt_s);
}

// Gives each tool the velocity of the step that starts at world.time_s.
void start_tool_velocities(World& world, double dt_s);

// Clears each tool's force and moment before a step's contacts are added.
void clear_tool_loads(World& world);

// Moves the tools to their pose at the end of the step (the motion is exact,
// not integrated), books the work done on the soil and the peak forces, and
// advances the clock; frozen tools (settling) stay and the clock stands.
void advance_tools_and_clock(World& world, double dt_s, bool tools_frozen);

}  // namespace soilbin
