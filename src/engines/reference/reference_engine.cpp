#include "engines/reference/reference_engine.hpp"

#include <algorithm>
#include <cmath>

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
      list_(skin_for(world_.discs)),
      loads_(implicit_damping_) {
    restore_friction();
    const std::size_t n = world_.discs.size();
    wall_es_.assign(kWallCount, std::vector<double>(n, 0.0));
    tool_es_.assign(world_.tools.size(), std::vector<double>(n, 0.0));
    start_tool_velocities(world_, dt_s_);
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
    tool_law_ = tool_laws(scenario_, world_.tools);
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
    loads_.begin_step(world_.discs);
    clear_tool_loads(world_);
    loads_.add_body_loads(world_.discs, gravity_m_per_s2_, global_damping_per_s_);
    add_pair_loads();
    add_wall_loads();
    add_tool_loads();
    integrate();
    advance_tools_and_clock(world_, dt_s_, tools_frozen_);
}

void ReferenceEngine::add_pair_loads() {
    std::size_t touching = 0;
    for (PairEntry& pair : list_.pairs())
        if (loads_.add_disc_pair(soil_, world_.discs, world_.bonds, pair.i, pair.j, pair.bond, pair.es_N,
                                 world_.time_s, dt_s_))
            ++touching;
    world_.touching_pairs = touching;
}

void ReferenceEngine::add_wall_loads() {
    Discs& d = world_.discs;
    for (std::size_t k = 0; k < d.size(); ++k) {
        const auto walls = wall_surfaces(scenario_.bin, d.position(k));
        for (int w = 0; w < kWallCount; ++w) {
            double& es = wall_es_[w][k];
            if (walls[w].gap_m >= d.r_m[k]) es = 0.0;
            else loads_.add_rigid(wall_, d, k, walls[w], Vec2{}, es, dt_s_);
        }
    }
}

void ReferenceEngine::add_tool_loads() {
    Discs& d = world_.discs;
    if (d.size() == 0) return;
    const double r_max = *std::max_element(d.r_m.begin(), d.r_m.end());
    std::size_t contacts = 0;
    for (std::size_t t = 0; t < world_.tools.size(); ++t) {
        Tool& tool = world_.tools[t];
        const Box box = tool_box(tool);
        std::vector<double>& history = tool_es_[t];
        for (std::size_t k = 0; k < d.size(); ++k) {
            const Vec2 c = d.position(k);
            const std::optional<SurfaceContact> s = box.near(c, r_max) ? tool_surface(tool, c, d.r_m[k]) : std::nullopt;
            if (!s) {
                history[k] = 0.0;
                continue;
            }
            ++contacts;
            loads_.add_tool_contact(tool_law_[t], d, k, tool, *s, history[k], dt_s_);
        }
    }
    world_.tool_contacts = contacts;
}

void ReferenceEngine::integrate() {
    Discs& d = world_.discs;
    const double dt = dt_s_;
    for (std::size_t k = 0; k < d.size(); ++k) {
        if (!d.prescribed[k]) {
            const bonds::VelocityIncrement du = loads_.increment(d, k, dt);
            d.vx_m_per_s[k] += du.dvx_m_per_s;
            d.vy_m_per_s[k] += du.dvy_m_per_s;
            d.w_rad_per_s[k] += du.dw_rad_per_s;
        }
        d.x_m[k] += dt * d.vx_m_per_s[k];
        d.y_m[k] += dt * d.vy_m_per_s[k];
        d.angle_rad[k] += dt * d.w_rad_per_s[k];
    }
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
