#include "engines/reference/reference_engine.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "geometry/rigid_surfaces.hpp"
#include "motion/motion.hpp"
#include "scenario/derived.hpp"

namespace soilbin::reference {

namespace {

// Verlet skin: half the smallest diameter. The results do not depend on it (a
// test). On the paper bed this lists 3% more pairs than half this skin and
// rebuilds half as often; one and a half times it lists the next-nearest
// neighbours too, 50% more pairs (docs/performance.md).
double skin_for(const Discs& discs) {
    if (discs.size() == 0) return 1e-3;
    return *std::min_element(discs.r_m.begin(), discs.r_m.end());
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
      rigid_(skin_for(world_.discs)) {
    restore_friction();
    const std::size_t n = world_.discs.size();
    wall_es_.assign(kWallCount, std::vector<double>(n, 0.0));
    tool_es_.assign(world_.tools.size(), std::vector<double>(n, 0.0));
    start_tool_velocities(world_, dt_s_);
    update_neighbours(true);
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
    index_pairs();
}

void ReferenceEngine::index_pairs() {
    const auto& pairs = list_.pairs();
    pair_intact_.resize(pairs.size());
    const auto n = static_cast<std::ptrdiff_t>(pairs.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t p = 0; p < n; ++p)
        pair_intact_[p] = pairs[p].bond >= 0 && world_.bonds.intact(pairs[p].bond);
    neighbours_.build(list_, pair_intact_, world_.discs);
}

void ReferenceEngine::update_neighbours(bool force) {
    const Discs& d = world_.discs;
    if (list_.due(d, force, worst_move_sq_m2_)) {
        neighbours_.write_back_springs(list_);  // the list carries them over to its new pairs
        list_.update(d, true);
        index_pairs();
        rigid_.rebuild(scenario_.bin, d, world_.tools, wall_es_, tool_es_);
    } else if (rigid_.tools_moved_too_far(world_.tools)) {
        rigid_.rebuild_tools(d, world_.tools, tool_es_);
    }
    tool_shares_.resize(world_.tools.size());
    for (std::size_t t = 0; t < world_.tools.size(); ++t) tool_shares_[t].resize(rigid_.tool_discs(t).size());
}

void ReferenceEngine::step() {
    update_neighbours();
    clear_tool_loads(world_);
    Discs& d = world_.discs;
    tool_boxes_.resize(world_.tools.size());
    for (std::size_t t = 0; t < world_.tools.size(); ++t) tool_boxes_[t] = tool_box(world_.tools[t]);
    const auto threads = static_cast<std::size_t>(omp_get_max_threads());
    tallies_.resize(threads);
    for (ThreadTally& tally : tallies_) {  // a smaller team leaves some unswept
        tally.failures.clear();
        tally.touching_pairs = 0;
        tally.worst_move_sq_m2 = 0.0;
    }
    if (split_.threads() != threads || split_.first(threads) != d.size()) split_.reset(threads, d.size());
    for (auto* v : {&next_x_m_, &next_y_m_, &next_vx_m_per_s_, &next_vy_m_per_s_, &next_w_rad_per_s_})
        v->resize(d.size());

    const std::size_t groups = neighbours_.groups();
    const double started_s = omp_get_wtime();
#pragma omp parallel
    {
        const auto team = static_cast<std::size_t>(omp_get_num_threads());
        const auto thread = static_cast<std::size_t>(omp_get_thread_num());
        // Thread t's groups: those starting in its range of discs (a smaller
        // team than asked for splits the discs evenly).
        const auto first_group = [&](std::size_t t) {
            if (t == team) return groups;
            const std::size_t first = team == threads ? split_.first(t) : d.size() * t / team;
            return (first + kLanes - 1) / kLanes;
        };
        ThreadTally& tally = tallies_[thread];
        for (std::size_t g = first_group(thread); g < first_group(thread + 1); ++g) sweep_group(g, tally);
        tally.finished_s = omp_get_wtime();
    }
    // The ranges move towards equal finishing times.
    busy_s_.resize(threads);
    for (std::size_t t = 0; t < threads; ++t) busy_s_[t] = tallies_[t].finished_s - started_s;
    split_.rebalance(busy_s_);
    std::swap(d.x_m, next_x_m_);
    std::swap(d.y_m, next_y_m_);
    std::swap(d.vx_m_per_s, next_vx_m_per_s_);
    std::swap(d.vy_m_per_s, next_vy_m_per_s_);
    std::swap(d.w_rad_per_s, next_w_rad_per_s_);
    worst_move_sq_m2_ = 0.0;
    for (std::size_t t = 0; t < threads; ++t) worst_move_sq_m2_ = std::max(worst_move_sq_m2_, tallies_[t].worst_move_sq_m2);
    record_failures();
    sum_tool_loads();
    advance_tools_and_clock(world_, dt_s_, tools_frozen_);
}

namespace {
LoadSum lane_sum(const LaneSums& s, std::size_t l) {
    return {s.fx[l], s.fy[l], s.torque[l], {s.xx[l], s.xy[l], s.yy[l], s.xw[l], s.yw[l], s.ww[l]}};
}
void set_lane_sum(LaneSums& to, std::size_t l, const LoadSum& s) {
    to.fx[l] = s.fx_N, to.fy[l] = s.fy_N, to.torque[l] = s.torque_Nm;
    to.xx[l] = s.damping.xx, to.xy[l] = s.damping.xy, to.yy[l] = s.damping.yy;
    to.xw[l] = s.damping.xw, to.yw[l] = s.damping.yw, to.ww[l] = s.damping.ww;
}
}  // namespace

// Group g: its discs' sums open with the body load, take the pairs, then the
// walls and tools, in the order of a plain serial loop; then the discs move.
void ReferenceEngine::sweep_group(std::size_t g, ThreadTally& tally) {
    const Discs& d = world_.discs;
    const std::size_t k0 = g * kLanes, count = std::min(kLanes, d.size() - k0);
    LaneSums sums;
    LaneDiscs own;
    for (std::size_t l = 0; l < kLanes; ++l) {
        const std::size_t k = k0 + std::min(l, count - 1);  // a lane past the last disc repeats it (its entries are padding)
        own.x[l] = d.x_m[k], own.y[l] = d.y_m[k], own.vx[l] = d.vx_m_per_s[k], own.vy[l] = d.vy_m_per_s[k];
        own.w[l] = d.w_rad_per_s[k], own.r[l] = d.r_m[k];
        LoadSum sum;
        add_body_load(sum, d.m_kg[k], d.inertia_kgm2[k], d.velocity(k), d.w_rad_per_s[k], gravity_m_per_s2_,
                      global_damping_per_s_);
        set_lane_sum(sums, l, sum);
    }
    tally.group_failures.clear();
    tally.touching_pairs +=
        add_group_pairs(soil_, dt_s_, implicit_damping_, d, neighbours_, g, own, sums, tally.group_failures);
    for (const EntryFailure& f : tally.group_failures) {
        const auto p = static_cast<std::size_t>(neighbours_.pair()[f.entry]);
        tally.failures.push_back({p, list_.pairs()[p].bond, static_cast<bonds::FailureMode>(f.mode)});
    }
    const std::vector<std::int32_t>& near_rigid = rigid_.near_any();
    for (auto it = std::lower_bound(near_rigid.begin(), near_rigid.end(), static_cast<std::int32_t>(k0));
         it != near_rigid.end() && static_cast<std::size_t>(*it) < k0 + count; ++it) {
        const std::size_t l = static_cast<std::size_t>(*it) - k0;
        LoadSum sum = lane_sum(sums, l);
        add_rigid_loads(static_cast<std::size_t>(*it), sum);
        set_lane_sum(sums, l, sum);
    }
    move_group(k0, count, sums, tally);
}

// Several discs at once, with no branch: each lane does the scalar operations
// in the scalar order, so the bits are the same.
void ReferenceEngine::move_group(std::size_t k0, std::size_t count, const LaneSums& sums, ThreadTally& tally) {
    Discs& d = world_.discs;
    // Held discs keep their velocity; the flag as a double keeps the loop in lanes of doubles.
    alignas(64) double held[kLanes];
    for (std::size_t l = 0; l < count; ++l) held[l] = d.prescribed[k0 + l] != 0 ? 1.0 : 0.0;
    const double *m = d.m_kg.data() + k0, *inertia = d.inertia_kgm2.data() + k0;
    const double *x = d.x_m.data() + k0, *y = d.y_m.data() + k0;
    const double *vx = d.vx_m_per_s.data() + k0, *vy = d.vy_m_per_s.data() + k0, *w = d.w_rad_per_s.data() + k0;
    double *x1 = next_x_m_.data() + k0, *y1 = next_y_m_.data() + k0;
    double *vx1 = next_vx_m_per_s_.data() + k0, *vy1 = next_vy_m_per_s_.data() + k0;
    double* w1 = next_w_rad_per_s_.data() + k0;
    double *angle = d.angle_rad.data() + k0, *fx = d.fx_N.data() + k0, *fy = d.fy_N.data() + k0;
    double* torque = d.torque_Nm.data() + k0;
    const double *x0 = list_.x_at_build() + k0, *y0 = list_.y_at_build() + k0;
    const double dt = dt_s_;
    double worst_sq = tally.worst_move_sq_m2;
#pragma omp simd reduction(max : worst_sq)
    for (std::size_t l = 0; l < count; ++l) {
        const bonds::DampingMatrix damping{sums.xx[l], sums.xy[l], sums.yy[l], sums.xw[l], sums.yw[l], sums.ww[l]};
        const bonds::VelocityIncrement du =
            bonds::implicit_increment(m[l], inertia[l], damping, sums.fx[l], sums.fy[l], sums.torque[l], dt);
        const bool keeps = held[l] != 0.0;
        vx1[l] = keeps ? vx[l] : vx[l] + du.dvx_m_per_s;
        vy1[l] = keeps ? vy[l] : vy[l] + du.dvy_m_per_s;
        w1[l] = keeps ? w[l] : w[l] + du.dw_rad_per_s;
        x1[l] = x[l] + dt * vx1[l];
        y1[l] = y[l] + dt * vy1[l];
        angle[l] += dt * w1[l];  // read by no pair: updated in place
        fx[l] = sums.fx[l];
        fy[l] = sums.fy[l];
        torque[l] = sums.torque[l];
        const double mx = x1[l] - x0[l], my = y1[l] - y0[l];
        worst_sq = std::max(worst_sq, mx * mx + my * my);
    }
    tally.worst_move_sq_m2 = worst_sq;
}

// Failures are recorded once the step is over, so that no thread reads a
// bond's state while another writes it; their order does not matter (counts
// and the first failure time of one step).
void ReferenceEngine::record_failures() {
    world_.touching_pairs = 0;
    for (const ThreadTally& tally : tallies_) {
        world_.touching_pairs += tally.touching_pairs;
        for (const ThreadTally::Failure& f : tally.failures) {
            world_.bonds.record_failure(f.bond, f.mode, world_.time_s);
            pair_intact_[f.pair] = 0;
        }
    }
}

// Disc k's walls and tools, after its pairs.
void ReferenceEngine::add_rigid_loads(std::size_t k, LoadSum& sum) {
    const Discs& d = world_.discs;
    const double r = d.r_m[k];
    if (rigid_.near_wall(k)) {
        const auto walls = wall_surfaces(scenario_.bin, d.position(k));
        for (int w = 0; w < kWallCount; ++w) {
            double& es = wall_es_[w][k];
            if (walls[w].gap_m >= r) {
                es = 0.0;
                continue;
            }
            const ContactOutcome c =
                evaluate_rigid_contact(wall_, d.velocity(k), d.w_rad_per_s[k], r, walls[w], Vec2{}, es, dt_s_);
            add_rigid_outcome(sum, implicit_damping_, c, r);
        }
    }
    for (std::size_t t = 0; t < world_.tools.size(); ++t) {
        const std::int32_t slot = rigid_.tool_slot(t, k);
        if (slot < 0) continue;
        ToolShare& share = tool_shares_[t][static_cast<std::size_t>(slot)];
        share.touching = 0;
        const Tool& tool = world_.tools[t];
        const Vec2 c = d.position(k);
        const std::optional<SurfaceContact> s =
            tool_boxes_[t].near(c, list_.largest_radius_m()) ? tool_surface(tool, c, r) : std::nullopt;
        if (!s) {
            tool_es_[t][k] = 0.0;
            continue;
        }
        const ContactOutcome o = evaluate_rigid_contact(tool_law_[t], d.velocity(k), d.w_rad_per_s[k], r, *s,
                                                        tool.velocity_m_per_s, tool_es_[t][k], dt_s_);
        add_rigid_outcome(sum, implicit_damping_, o, r);
        share = {tool_reaction(c, r, *s, o.load, tool.offset_m), 1};
    }
}

// The tools' loads, summed over their discs in ascending order, whatever the threads.
void ReferenceEngine::sum_tool_loads() {
    std::size_t contacts = 0;
    for (std::size_t t = 0; t < world_.tools.size(); ++t) {
        Tool& tool = world_.tools[t];
        for (const ToolShare& share : tool_shares_[t]) {
            if (!share.touching) continue;
            ++contacts;
            tool.force_N += share.reaction.force_N;
            tool.moment_Nm += share.reaction.moment_Nm;
        }
    }
    world_.tool_contacts = contacts;
}

std::size_t ReferenceEngine::install_bonds(double min_overlap_m) {
    const Discs& d = world_.discs;
    update_neighbours(true);
    std::size_t installed = 0;
    for (std::size_t p = 0; p < list_.pairs().size(); ++p) {
        PairEntry& pair = list_.pairs()[p];
        if (pair.bond >= 0) continue;
        const double dist = length(d.position(pair.j) - d.position(pair.i));
        if (d.r_m[pair.i] + d.r_m[pair.j] - dist > min_overlap_m) {
            pair.bond = world_.bonds.install(pair.i, pair.j);
            list_.springs_N()[p] = 0.0;  // a new bond starts unstressed in shear
            ++installed;
        }
    }
    index_pairs();
    return installed;
}

double ReferenceEngine::max_overlap_m() {
    const Discs& d = world_.discs;
    update_neighbours();
    double worst = 0.0;
    for (const PairEntry& pair : list_.pairs()) {
        const double dist = length(d.position(pair.j) - d.position(pair.i));
        worst = std::max(worst, d.r_m[pair.i] + d.r_m[pair.j] - dist);
    }
    return worst;
}

nlohmann::json ReferenceEngine::details() const {
    return {{"neighbour_list_builds", list_.builds()}, {"tool_list_builds", rigid_.tool_builds()},
            {"listed_pairs", list_.pairs().size()},
            {"thread_first_discs", [&] {
                 std::vector<std::size_t> first;
                 for (std::size_t t = 0; t < split_.threads(); ++t) first.push_back(split_.first(t));
                 return first;
             }()},
            {"verlet_skin_m", list_.skin_m()},
            {"damping_scheme", implicit_damping_ ? "implicit_per_disc" : "explicit_paper"}};
}

}  // namespace soilbin::reference
