#include "engines/reference/reference_engine.hpp"

#include <algorithm>
#include <cmath>

#include "bonds/pair_kinematics.hpp"
#include "geometry/rigid_surfaces.hpp"
#include "motion/motion.hpp"
#include "scenario/derived.hpp"

namespace soilbin::reference {

namespace {
// Verlet skin: a quarter of the smallest diameter keeps rebuilds rare in the
// quasi-static bed while the pair list stays short.
double skin_for(const Discs& discs) {
    if (discs.size() == 0) return 1e-3;
    return 0.5 * *std::min_element(discs.r_m.begin(), discs.r_m.end());
}
}  // namespace

ReferenceEngine::ReferenceEngine(const Scenario& scenario, World world)
    : scenario_(scenario),
      world_(std::move(world)),
      soil_(soil_law(scenario)),
      wall_(rigid_law(scenario, scenario.bin.wall_friction_deg)),
      dt_s_(scenario.run.dt_s),
      gravity_m_per_s2_(scenario.run.gravity_m_per_s2),
      global_damping_per_s_(scenario.run.global_damping_per_s),
      implicit_damping_(scenario.contact.damping == DampingScheme::implicit_per_disc),
      list_(skin_for(world_.discs)) {
    restore_friction();
    const std::size_t n = world_.discs.size();
    wall_es_.assign(kWallCount, std::vector<double>(n, 0.0));
    tool_es_.assign(world_.tools.size(), std::vector<double>(n, 0.0));
    for (Tool& tool : world_.tools)
        tool.velocity_m_per_s = motion_velocity_m_per_s(tool.settings.motion, world_.time_s, dt_s_);
    list_.update(world_.discs, true);
    link_bonds_to_pairs();
}

void ReferenceEngine::set_uniform_friction_deg(double friction_deg) {
    const double tan_phi = rigid_law(scenario_, friction_deg).tan_phi;
    soil_.tan_phi = wall_.tan_phi = tan_phi;
    for (bonds::LawParams& law : tool_law_) law.tan_phi = tan_phi;
}

void ReferenceEngine::restore_friction() {
    soil_ = soil_law(scenario_);
    wall_ = rigid_law(scenario_, scenario_.bin.wall_friction_deg);
    tool_law_.clear();
    for (const Tool& tool : world_.tools) tool_law_.push_back(rigid_law(scenario_, tool.settings.friction_deg));
}

void ReferenceEngine::link_bonds_to_pairs() {
    // Bonds are installed from a list sorted by (i, j), so one merge pass finds them.
    auto& pairs = list_.pairs();
    const bonds::BondTable& table = world_.bonds;
    std::size_t p = 0;
    for (std::size_t b = 0; b < table.size(); ++b) {
        const std::int32_t i = table.first(b), j = table.second(b);
        while (p < pairs.size() && (pairs[p].i < i || (pairs[p].i == i && pairs[p].j < j))) ++p;
        if (p < pairs.size() && pairs[p].i == i && pairs[p].j == j) pairs[p].bond = static_cast<std::int32_t>(b);
    }
}

void ReferenceEngine::step() {
    list_.update(world_.discs);
    clear_loads();
    add_body_loads();
    add_pair_loads();
    add_wall_loads();
    add_tool_loads();
    integrate();
    advance_tools();
}

void ReferenceEngine::clear_loads() {
    Discs& d = world_.discs;
    std::fill(d.fx_N.begin(), d.fx_N.end(), 0.0);
    std::fill(d.fy_N.begin(), d.fy_N.end(), 0.0);
    std::fill(d.torque_Nm.begin(), d.torque_Nm.end(), 0.0);
    damping_.assign(d.size(), bonds::DampingMatrix{});
}

void ReferenceEngine::add_body_loads() {
    Discs& d = world_.discs;
    for (std::size_t k = 0; k < d.size(); ++k) {
        d.fy_N[k] -= d.m_kg[k] * gravity_m_per_s2_;
        if (global_damping_per_s_ > 0.0) {
            const double c = global_damping_per_s_ * d.m_kg[k];
            d.fx_N[k] -= c * d.vx_m_per_s[k];
            d.fy_N[k] -= c * d.vy_m_per_s[k];
            d.torque_Nm[k] -= global_damping_per_s_ * d.inertia_kgm2[k] * d.w_rad_per_s[k];
            damping_[k].xx += c;
            damping_[k].yy += c;
            damping_[k].ww += global_damping_per_s_ * d.inertia_kgm2[k];
        }
    }
}

void ReferenceEngine::apply(std::size_t k, const bonds::ContactFrame& frame, const bonds::PairForce& f,
                            const bonds::PairLoad& load, bool as_first) {
    Discs& d = world_.discs;
    const double sign = as_first ? 1.0 : -1.0;
    d.fx_N[k] += sign * load.force_on_i_N.x;
    d.fy_N[k] += sign * load.force_on_i_N.y;
    d.torque_Nm[k] += as_first ? load.torque_i_Nm : load.torque_j_Nm;
    if (implicit_damping_) {
        const double lever = as_first ? world_.discs.r_m[k] : -world_.discs.r_m[k];
        bonds::add_normal_dashpot(damping_[k], frame.n, f.cn_Ns_per_m);
        bonds::add_tangential_dashpot(damping_[k], frame.t, lever, f.cs_Ns_per_m);
    }
}

void ReferenceEngine::add_pair_loads() {
    const Discs& d = world_.discs;
    bonds::BondTable& table = world_.bonds;
    std::size_t touching = 0;
    for (PairEntry& pair : list_.pairs()) {
        const std::int32_t i = pair.i, j = pair.j;
        const double dx = d.x_m[j] - d.x_m[i], dy = d.y_m[j] - d.y_m[i];
        const double dist_sq = dx * dx + dy * dy;
        const double sum_r = d.r_m[i] + d.r_m[j];
        bool intact = pair.bond >= 0 && table.intact(pair.bond);
        if (!intact && dist_sq >= sum_r * sum_r) {
            pair.es_N = 0.0;  // apart and unbonded: no force, no history
            continue;
        }
        bonds::ContactFrame frame;
        const bonds::PairKinematics kin = bonds::disc_disc_kinematics(
            d.position(i), d.position(j), d.velocity(i), d.velocity(j), d.w_rad_per_s[i], d.w_rad_per_s[j],
            d.r_m[i], d.r_m[j], std::sqrt(dist_sq), frame);
        const bonds::PairForce f = bonds::pair_force(soil_, kin, dt_s_, pair.es_N, intact);
        if (f.failed != bonds::FailureMode::none) table.record_failure(pair.bond, f.failed, world_.time_s);
        if (kin.delta_m > 0.0) ++touching;
        const bonds::PairLoad load = bonds::pair_load(frame, f, d.r_m[i], d.r_m[j]);
        apply(i, frame, f, load, true);
        apply(j, frame, f, load, false);
    }
    world_.touching_pairs = touching;
}

void ReferenceEngine::add_wall_loads() {
    const Discs& d = world_.discs;
    for (std::size_t k = 0; k < d.size(); ++k) {
        const auto walls = wall_surfaces(scenario_.bin, d.position(k));
        for (int w = 0; w < kWallCount; ++w) {
            double& es = wall_es_[w][k];
            if (walls[w].gap_m >= d.r_m[k]) {
                es = 0.0;
                continue;
            }
            bonds::ContactFrame frame;
            const bonds::PairKinematics kin = bonds::disc_rigid_kinematics(
                walls[w].n, d.velocity(k), d.w_rad_per_s[k], d.r_m[k], walls[w].gap_m, Vec2{}, frame);
            const bonds::PairForce f = bonds::frictional_contact(wall_, kin, dt_s_, es);
            apply(k, frame, f, bonds::pair_load(frame, f, d.r_m[k], 0.0), true);
        }
    }
}

void ReferenceEngine::add_tool_loads() {
    const Discs& d = world_.discs;
    if (d.size() == 0) return;
    const double r_max = *std::max_element(d.r_m.begin(), d.r_m.end());
    std::size_t contacts = 0;
    for (std::size_t t = 0; t < world_.tools.size(); ++t) {
        Tool& tool = world_.tools[t];
        tool.force_N = {};
        tool.moment_Nm = 0.0;
        const Box box = tool_box(tool);
        const Vec2 origin = tool.offset_m;
        std::vector<double>& history = tool_es_[t];
        for (std::size_t k = 0; k < d.size(); ++k) {
            const Vec2 c = d.position(k);
            const std::optional<SurfaceContact> s = box.near(c, r_max) ? tool_surface(tool, c, d.r_m[k]) : std::nullopt;
            if (!s) {
                history[k] = 0.0;
                continue;
            }
            ++contacts;
            bonds::ContactFrame frame;
            const bonds::PairKinematics kin = bonds::disc_rigid_kinematics(
                s->n, d.velocity(k), d.w_rad_per_s[k], d.r_m[k], s->gap_m, tool.velocity_m_per_s, frame);
            const bonds::PairForce f = bonds::frictional_contact(tool_law_[t], kin, dt_s_, history[k]);
            const bonds::PairLoad load = bonds::pair_load(frame, f, d.r_m[k], 0.0);
            apply(k, frame, f, load, true);
            // The reaction acts on the tool at the contact point.
            const Vec2 on_tool = -1.0 * load.force_on_i_N;
            tool.force_N += on_tool;
            tool.moment_Nm += cross(c + d.r_m[k] * s->n - origin, on_tool);
        }
    }
    world_.tool_contacts = contacts;
}

void ReferenceEngine::integrate() {
    Discs& d = world_.discs;
    const double dt = dt_s_;
    for (std::size_t k = 0; k < d.size(); ++k) {
        if (!d.prescribed[k]) {
            const bonds::VelocityIncrement du =
                bonds::implicit_increment(d.m_kg[k], d.inertia_kgm2[k], damping_[k], d.fx_N[k], d.fy_N[k], d.torque_Nm[k], dt);
            d.vx_m_per_s[k] += du.dvx_m_per_s;
            d.vy_m_per_s[k] += du.dvy_m_per_s;
            d.w_rad_per_s[k] += du.dw_rad_per_s;
        }
        d.x_m[k] += dt * d.vx_m_per_s[k];
        d.y_m[k] += dt * d.vy_m_per_s[k];
        d.angle_rad[k] += dt * d.w_rad_per_s[k];
    }
}

void ReferenceEngine::advance_tools() {
    if (!tools_frozen_) {
        const double t_next = world_.time_s + dt_s_;
        for (Tool& tool : world_.tools) {
            const Vec2 next = motion_offset_m(tool.settings.motion, t_next);
            // Work done on the soil: minus the soil's force on the tool along its path.
            tool.work_on_soil_J -= dot(tool.force_N, next - tool.offset_m);
            tool.offset_m = next;
            tool.velocity_m_per_s = motion_velocity_m_per_s(tool.settings.motion, t_next, dt_s_);
            tool.peak_force_N = std::max(tool.peak_force_N, length(tool.force_N));
            tool.peak_abs_force_N = {std::max(tool.peak_abs_force_N.x, std::fabs(tool.force_N.x)),
                                     std::max(tool.peak_abs_force_N.y, std::fabs(tool.force_N.y))};
        }
        world_.time_s = t_next;
    }
    ++world_.step;
}

std::size_t ReferenceEngine::install_bonds(double min_overlap_m) {
    const Discs& d = world_.discs;
    list_.update(d, true);
    std::size_t installed = 0;
    for (PairEntry& pair : list_.pairs()) {
        if (pair.bond >= 0) continue;
        const double dist = length(d.position(pair.j) - d.position(pair.i));
        if (d.r_m[pair.i] + d.r_m[pair.j] - dist > min_overlap_m) {
            pair.bond = world_.bonds.install(pair.i, pair.j);
            pair.es_N = 0.0;  // a new bond starts unstressed in shear
            ++installed;
        }
    }
    return installed;
}

double ReferenceEngine::max_overlap_m() {
    const Discs& d = world_.discs;
    list_.update(d);
    double worst = 0.0;
    for (const PairEntry& pair : list_.pairs()) {
        const double dist = length(d.position(pair.j) - d.position(pair.i));
        worst = std::max(worst, d.r_m[pair.i] + d.r_m[pair.j] - dist);
    }
    return worst;
}

nlohmann::json ReferenceEngine::details() const {
    return {{"neighbour_list_builds", list_.builds()}, {"verlet_skin_m", list_.skin_m()},
            {"damping_scheme", implicit_damping_ ? "implicit_per_disc" : "explicit_paper"}};
}

}  // namespace soilbin::reference
