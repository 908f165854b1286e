#include "engines/common/disc_loads.hpp"

#include <algorithm>
#include <cmath>

#include "motion/motion.hpp"
#include "scenario/derived.hpp"

namespace soilbin {

void DiscLoads::begin_step(const Discs& d) { sums_.assign(d.size(), LoadSum{}); }

void DiscLoads::add_body_loads(const Discs& d, double gravity_m_per_s2, double gamma_per_s) {
    for (std::size_t k = 0; k < d.size(); ++k)
        add_body_load(sums_[k], d.m_kg[k], d.inertia_kgm2[k], d.velocity(k), d.w_rad_per_s[k], gravity_m_per_s2,
                      gamma_per_s);
}

bool DiscLoads::add_disc_pair(const bonds::LawParams& law, const Discs& d, bonds::BondTable& table, std::int32_t i,
                              std::int32_t j, std::int32_t bond, double& es_N, double time_s, double dt_s) {
    bool intact = bond >= 0 && table.intact(bond);
    ContactOutcome c;
    if (!evaluate_disc_pair(law, d, i, j, intact, es_N, dt_s, c)) return false;
    if (c.force.failed != bonds::FailureMode::none) table.record_failure(bond, c.force.failed, time_s);
    add_pair_load(sums_[i], sums_[j], implicit_, c, d.r_m[i], d.r_m[j]);
    return c.touching;
}

ContactOutcome DiscLoads::add_rigid(const bonds::LawParams& law, const Discs& d, std::size_t k,
                                    const SurfaceContact& surface, Vec2 v_body, double& es_N, double dt_s) {
    const ContactOutcome c =
        evaluate_rigid_contact(law, d.velocity(k), d.w_rad_per_s[k], d.r_m[k], surface, v_body, es_N, dt_s);
    add_rigid_outcome(sums_[k], implicit_, c, d.r_m[k]);
    return c;
}

void DiscLoads::add_tool_contact(const bonds::LawParams& law, const Discs& d, std::size_t k, Tool& tool,
                                 const SurfaceContact& surface, double& es_N, double dt_s) {
    const ContactOutcome c = add_rigid(law, d, k, surface, tool.velocity_m_per_s, es_N, dt_s);
    const ToolReaction reaction = tool_reaction(d.position(k), d.r_m[k], surface, c, tool.offset_m);
    tool.force_N += reaction.force_N;
    tool.moment_Nm += reaction.moment_Nm;
}

void DiscLoads::publish(Discs& d) const {
    for (std::size_t k = 0; k < d.size(); ++k) {
        d.fx_N[k] = sums_[k].fx_N;
        d.fy_N[k] = sums_[k].fy_N;
        d.torque_Nm[k] = sums_[k].torque_Nm;
    }
}

bonds::VelocityIncrement DiscLoads::increment(const Discs& d, std::size_t k, double dt_s) const {
    return velocity_increment(d, k, sums_[k], dt_s);
}

ContactLaws contact_laws(const Scenario& scenario, const std::vector<Tool>& tools,
                         std::optional<double> uniform_friction_deg) {
    ContactLaws laws{soil_law(scenario), rigid_law(scenario, scenario.bin.wall_friction_deg), {}};
    for (const Tool& tool : tools) laws.tools.push_back(rigid_law(scenario, tool.settings.friction_deg));
    if (uniform_friction_deg) {
        const double tan_phi = rigid_law(scenario, *uniform_friction_deg).tan_phi;
        laws.soil.tan_phi = laws.wall.tan_phi = tan_phi;
        for (bonds::LawParams& law : laws.tools) law.tan_phi = tan_phi;
    }
    return laws;
}

void start_tool_velocities(World& world, double dt_s) {
    for (Tool& tool : world.tools)
        tool.velocity_m_per_s = motion_velocity_m_per_s(tool.settings.motion, world.time_s, dt_s);
}

void clear_tool_loads(World& world) {
    for (Tool& tool : world.tools) {
        tool.force_N = {};
        tool.moment_Nm = 0.0;
    }
}

void advance_tools_and_clock(World& world, double dt_s, bool tools_frozen) {
    if (!tools_frozen) {
        const double t_next = world.time_s + dt_s;
        for (Tool& tool : world.tools) {
            const Vec2 next = motion_offset_m(tool.settings.motion, t_next);
            // Work done on the soil: minus the soil's force on the tool along its path.
            tool.work_on_soil_J -= dot(tool.force_N, next - tool.offset_m);
            tool.offset_m = next;
            tool.velocity_m_per_s = motion_velocity_m_per_s(tool.settings.motion, t_next, dt_s);
            tool.peak_force_N = std::max(tool.peak_force_N, length(tool.force_N));
            tool.peak_abs_force_N = {std::max(tool.peak_abs_force_N.x, std::fabs(tool.force_N.x)),
                                     std::max(tool.peak_abs_force_N.y, std::fabs(tool.force_N.y))};
        }
        world.time_s = t_next;
    }
    ++world.step;
}

}  // namespace soilbin
