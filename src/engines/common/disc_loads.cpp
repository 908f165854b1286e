#include "engines/common/disc_loads.hpp"

#include <algorithm>
#include <cmath>

#include "motion/motion.hpp"
#include "scenario/derived.hpp"

namespace soilbin {

void DiscLoads::begin_step(Discs& d) {
    std::fill(d.fx_N.begin(), d.fx_N.end(), 0.0);
    std::fill(d.fy_N.begin(), d.fy_N.end(), 0.0);
    std::fill(d.torque_Nm.begin(), d.torque_Nm.end(), 0.0);
    damping_.assign(d.size(), bonds::DampingMatrix{});
}

void DiscLoads::add_body_loads(Discs& d, double gravity_m_per_s2, double gamma_per_s) {
    for (std::size_t k = 0; k < d.size(); ++k) {
        d.fy_N[k] -= d.m_kg[k] * gravity_m_per_s2;
        if (gamma_per_s > 0.0) {
            const double c = gamma_per_s * d.m_kg[k];
            d.fx_N[k] -= c * d.vx_m_per_s[k];
            d.fy_N[k] -= c * d.vy_m_per_s[k];
            d.torque_Nm[k] -= gamma_per_s * d.inertia_kgm2[k] * d.w_rad_per_s[k];
            damping_[k].xx += c;
            damping_[k].yy += c;
            damping_[k].ww += gamma_per_s * d.inertia_kgm2[k];
        }
    }
}

void DiscLoads::add(Discs& d, std::size_t k, const bonds::ContactFrame& frame, const bonds::PairForce& f,
                    Vec2 force_N, double torque_Nm, double lever_m) {
    d.fx_N[k] += force_N.x;
    d.fy_N[k] += force_N.y;
    d.torque_Nm[k] += torque_Nm;
    if (implicit_) {
        bonds::add_normal_dashpot(damping_[k], frame.n, f.cn_Ns_per_m);
        bonds::add_tangential_dashpot(damping_[k], frame.t, lever_m, f.cs_Ns_per_m);
    }
}

bool DiscLoads::add_disc_pair(const bonds::LawParams& law, Discs& d, bonds::BondTable& table, std::int32_t i,
                              std::int32_t j, std::int32_t bond, double& es_N, double time_s, double dt_s) {
    const double dx = d.x_m[j] - d.x_m[i], dy = d.y_m[j] - d.y_m[i];
    const double dist_sq = dx * dx + dy * dy;
    const double sum_r = d.r_m[i] + d.r_m[j];
    bool intact = bond >= 0 && table.intact(bond);
    if (!intact && dist_sq >= sum_r * sum_r) {
        es_N = 0.0;  // apart and unbonded: no force, no history
        return false;
    }
    bonds::ContactFrame frame;
    const bonds::PairKinematics kin =
        bonds::disc_disc_kinematics(d.position(i), d.position(j), d.velocity(i), d.velocity(j), d.w_rad_per_s[i],
                                    d.w_rad_per_s[j], d.r_m[i], d.r_m[j], std::sqrt(dist_sq), frame);
    const bonds::PairForce f = bonds::pair_force(law, kin, dt_s, es_N, intact);
    if (f.failed != bonds::FailureMode::none) table.record_failure(bond, f.failed, time_s);
    const bonds::PairLoad load = bonds::pair_load(frame, f, d.r_m[i], d.r_m[j]);
    add(d, i, frame, f, load.force_on_i_N, load.torque_i_Nm, d.r_m[i]);
    add(d, j, frame, f, -1.0 * load.force_on_i_N, load.torque_j_Nm, -d.r_m[j]);
    return kin.delta_m > 0.0;
}

bonds::PairLoad DiscLoads::add_rigid(const bonds::LawParams& law, Discs& d, std::size_t k,
                                     const SurfaceContact& surface, Vec2 v_body, double& es_N, double dt_s) {
    bonds::ContactFrame frame;
    const bonds::PairKinematics kin =
        bonds::disc_rigid_kinematics(surface.n, d.velocity(k), d.w_rad_per_s[k], d.r_m[k], surface.gap_m, v_body, frame);
    const bonds::PairForce f = bonds::frictional_contact(law, kin, dt_s, es_N);
    const bonds::PairLoad load = bonds::pair_load(frame, f, d.r_m[k], 0.0);
    add(d, k, frame, f, load.force_on_i_N, load.torque_i_Nm, d.r_m[k]);
    return load;
}

void DiscLoads::add_tool_contact(const bonds::LawParams& law, Discs& d, std::size_t k, Tool& tool,
                                 const SurfaceContact& surface, double& es_N, double dt_s) {
    const bonds::PairLoad load = add_rigid(law, d, k, surface, tool.velocity_m_per_s, es_N, dt_s);
    // The reaction acts on the tool at the contact point.
    const Vec2 on_tool = -1.0 * load.force_on_i_N;
    const Vec2 contact_point = d.position(k) + d.r_m[k] * surface.n;
    tool.force_N += on_tool;
    tool.moment_Nm += cross(contact_point - tool.offset_m, on_tool);
}

bonds::VelocityIncrement DiscLoads::increment(const Discs& d, std::size_t k, double dt_s) const {
    return bonds::implicit_increment(d.m_kg[k], d.inertia_kgm2[k], damping_[k], d.fx_N[k], d.fy_N[k], d.torque_Nm[k],
                                     dt_s);
}

std::vector<bonds::LawParams> tool_laws(const Scenario& scenario, const std::vector<Tool>& tools) {
    std::vector<bonds::LawParams> laws;
    for (const Tool& tool : tools) laws.push_back(rigid_law(scenario, tool.settings.friction_deg));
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
