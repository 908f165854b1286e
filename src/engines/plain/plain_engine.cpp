#include "engines/plain/plain_engine.hpp"

#include <algorithm>
#include <cmath>

#include "engines/common/close_pairs.hpp"
#include "geometry/rigid_surfaces.hpp"
#include "scenario/derived.hpp"

namespace soilbin::plain {

PlainEngine::PlainEngine(const Scenario& scenario, World world)
    : scenario_(scenario),
      world_(std::move(world)),
      controls_(StepControls::of_run(scenario)),
      laws_(contact_laws(scenario, world_.tools)),
      loads_(scenario.contact.damping == DampingScheme::implicit_per_disc) {
    const Discs& d = world_.discs;
    for (std::size_t b = 0; b < world_.bonds.size(); ++b) {
        const auto bond = static_cast<std::int32_t>(b);
        const std::int32_t i = world_.bonds.first(bond), j = world_.bonds.second(bond);
        const std::uint64_t pair = pair_key(std::min(i, j), std::max(i, j));
        bond_of_[pair] = bond;
        pair_es_[pair] = world_.bonds.shear_spring_N(bond);  // the friction spring it was bonded with
    }
    wall_es_.assign(kWallCount, std::vector<double>(d.size(), 0.0));
    tool_es_.assign(world_.tools.size(), std::vector<double>(d.size(), 0.0));
    start_tool_velocities(world_, scenario.run.dt_s);
}

void PlainEngine::step() {
    Discs& d = world_.discs;
    const double dt = scenario_.run.dt_s;
    const std::size_t n = d.size();
    // 1. Body loads: gravity, and damping to ground while a bed is prepared.
    loads_.begin_step(d);
    clear_tool_loads(world_);
    loads_.add_body_loads(d, controls_.gravity_m_per_s2, controls_.global_damping_per_s);

    // 2. Pairs, bonded or touching, through the law (eqs. 1-10); a pair's
    //    tangential spring lives on while it is not zero (a pair apart has none).
    std::unordered_map<std::uint64_t, double> next_es;
    std::size_t touching = 0;
    const std::vector<std::vector<std::int32_t>> pairs = candidate_pairs();
    for (std::size_t a = 0; a < n; ++a) {
        const auto i = static_cast<std::int32_t>(a);
        for (const std::int32_t j : pairs[a]) {
            const std::uint64_t pair = pair_key(i, j);
            const auto bond = bond_of_.find(pair);
            const auto spring = pair_es_.find(pair);
            double es = spring == pair_es_.end() ? 0.0 : spring->second;
            touching += loads_.add_disc_pair(laws_.soil, d, world_.bonds, i, j,
                                             bond == bond_of_.end() ? -1 : bond->second, es, world_.time_s, dt);
            if (es != 0.0 || std::signbit(es)) next_es.emplace(pair, es);
        }
    }
    pair_es_.swap(next_es);

    // 3. Walls, then tools, as frictional contacts (eqs. 2, 4, 10); a surface
    //    the disc does not reach clears its spring.
    for (std::size_t k = 0; k < n; ++k) {
        const auto walls = wall_surfaces(scenario_.bin, d.position(k));
        for (int w = 0; w < kWallCount; ++w) {
            if (walls[w].gap_m >= d.r_m[k])
                wall_es_[w][k] = 0.0;
            else
                loads_.add_rigid(laws_.wall, d, k, walls[w], Vec2{}, wall_es_[w][k], dt);
        }
    }
    std::size_t tool_contacts = 0;
    for (std::size_t t = 0; t < world_.tools.size(); ++t) {
        Tool& tool = world_.tools[t];
        const Box box = tool_box(tool);
        for (std::size_t k = 0; k < n; ++k) {
            const std::optional<SurfaceContact> c =
                box.near(d.position(k), d.r_m[k]) ? tool_surface(tool, d.position(k), d.r_m[k]) : std::nullopt;
            if (!c) {
                tool_es_[t][k] = 0.0;
                continue;
            }
            loads_.add_tool_contact(laws_.tools[t], d, k, tool, *c, tool_es_[t][k], dt);
            ++tool_contacts;
        }
    }

    // 4. The semi-implicit update, each disc's own dashpots implicit; a
    //    prescribed disc keeps its velocity. 5. The tools' next pose.
    for (std::size_t k = 0; k < n; ++k) {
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
    if (keeps_disc_loads_) loads_.publish(d);
    world_.touching_pairs = touching;
    world_.tool_contacts = tool_contacts;
    advance_tools_and_clock(world_, dt, controls_.tools_frozen);
}

std::vector<std::vector<std::int32_t>> PlainEngine::candidate_pairs() const {
    std::vector<std::vector<std::int32_t>> pairs = close_pairs_above(world_.discs);
    for (const auto& [pair, bond] : bond_of_)
        if (world_.bonds.intact(bond)) pairs[static_cast<std::size_t>(first_of(pair))].push_back(second_of(pair));
    for (auto& js : pairs) {
        std::sort(js.begin(), js.end());
        js.erase(std::unique(js.begin(), js.end()), js.end());
    }
    return pairs;
}

void PlainEngine::set_controls(const StepControls& controls) {
    controls_ = controls;
    laws_ = contact_laws(scenario_, world_.tools, controls.uniform_friction_deg);
}

std::vector<PairSpring> PlainEngine::pair_springs() const {
    std::vector<PairSpring> springs;
    for (const auto& [pair, es] : pair_es_) springs.push_back({first_of(pair), second_of(pair), es});
    return springs;
}

World PlainEngine::take_world() {
    for (const auto& [pair, bond] : bond_of_) {
        const auto spring = pair_es_.find(pair);
        world_.bonds.set_shear_spring_N(bond, spring == pair_es_.end() ? 0.0 : spring->second);
    }
    return std::move(world_);
}

std::optional<ContactHistory> PlainEngine::contact_history() const {
    std::vector<PairSpring> springs = pair_springs();
    std::sort(springs.begin(), springs.end(),
              [](const PairSpring& a, const PairSpring& b) { return pair_key(a.i, a.j) < pair_key(b.i, b.j); });
    return ContactHistory{std::move(springs), wall_es_, tool_es_};
}

void PlainEngine::restore_contact_history(const ContactHistory& history) {
    check_contact_history(history, wall_es_.size(), tool_es_.size(), world_.discs.size());
    pair_es_.clear();
    for (const PairSpring& s : history.pairs) pair_es_[pair_key(s.i, s.j)] = s.es_N;
    wall_es_ = history.walls_N;
    tool_es_ = history.tools_N;
}

nlohmann::json PlainEngine::details() const {
    return {{"pair_search", "cells one largest diameter wide, found anew each step"},
            {"damping_scheme",
             scenario_.contact.damping == DampingScheme::implicit_per_disc ? "implicit_per_disc" : "explicit_paper"}};
}

}  // namespace soilbin::plain
