#include "engines/reference/reference_engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <thread>
#include <utility>

#include <omp.h>

#include "geometry/rigid_surfaces.hpp"
#include "motion/motion.hpp"
#include "scenario/derived.hpp"

namespace soilbin::reference {

namespace {
// One turn of waiting on another thread's flag; now and then it gives the
// core away, in case that thread is waiting for one (more threads than cores).
inline void wait_a_turn(std::uint64_t& turns) {
    if (++turns % 1024 == 0) {
        std::this_thread::yield();
        return;
    }
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

// Discs that sum their pairs and move together (blocks start at its multiples).
constexpr std::size_t kMoveBlock = BlockLoads::kDiscs;

// Verlet skin: half the smallest diameter. The results do not depend on it (a
// test): a thinner skin rebuilds more often, a thicker one lists the
// next-nearest neighbours too.
double skin_for(const Discs& discs) {
    if (discs.size() == 0) return 1e-3;
    return *std::min_element(discs.r_m.begin(), discs.r_m.end());
}

// The active pairs' skin, as a share of the skin (neighbour_list.hpp): a
// thinner one sweeps fewer pairs and refreshes them more often. A tenth was
// the fastest on the loose scaling beds.
constexpr double kActiveSkinShare = 0.1;
}  // namespace

ReferenceEngine::ReferenceEngine(const Scenario& scenario, World world)
    : scenario_(scenario),
      world_(std::move(world)),
      laws_(contact_laws(scenario, world_.tools)),
      controls_(StepControls::of_run(scenario)),
      dt_s_(scenario.run.dt_s),
      implicit_damping_(scenario.contact.damping == DampingScheme::implicit_per_disc),
      list_(skin_for(world_.discs), kActiveSkinShare * skin_for(world_.discs)),
      rigid_(skin_for(world_.discs)) {
    const std::size_t n = world_.discs.size();
    wall_es_.assign(kWallCount, std::vector<double>(n, 0.0));
    tool_es_.assign(world_.tools.size(), std::vector<double>(n, 0.0));
    start_tool_velocities(world_, dt_s_);
    update_neighbours(true);
    link_bonds_to_pairs();
}

void ReferenceEngine::link_bonds_to_pairs() {
    list_.link_bonds(world_.discs, world_.bonds);
    active_pairs_changed();
}

void ReferenceEngine::active_pairs_changed() {
    kept_.resize(list_.pairs().size());
    incidence_.rebuild(list_, world_.discs.size(), kMoveBlock);
}

void ReferenceEngine::update_neighbours(bool force) {
    const Discs& d = world_.discs;
    const NeighbourList::Update change = list_.update(d, force, worst_move_sq_m2_, &world_.bonds);
    if (change != NeighbourList::Update::none) {
        active_pairs_changed();
        worst_move_sq_m2_ = 0.0;  // the discs are where the list was refreshed
    }
    if (change == NeighbourList::Update::rebuilt) {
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
    const Discs& d = world_.discs;
    tool_boxes_.resize(world_.tools.size());
    for (std::size_t t = 0; t < world_.tools.size(); ++t) tool_boxes_[t] = tool_box(world_.tools[t]);
    const auto threads = static_cast<std::size_t>(omp_get_max_threads());
    tallies_.resize(threads);
    for (ThreadTally& tally : tallies_) tally.worst_move_sq_m2 = 0.0;  // a smaller team leaves some unswept
    pair_blocks_.resize(threads);
    pair_rings_.resize(threads);
    block_loads_.resize(threads);
    disc_records_.resize(threads);
    if (split_.threads() != threads || split_.first(threads) != d.size()) split_.reset(threads, d.size());

    if (ready_threads_ != threads) {
        ready_ = std::make_unique<ReadyFlag[]>(threads);
        ready_threads_ = threads;
    }
    ++step_serial_;

    const double started_s = omp_get_wtime();
#pragma omp parallel
    {
        const auto team = static_cast<std::size_t>(omp_get_num_threads());
        const auto thread = static_cast<std::size_t>(omp_get_thread_num());
        // A smaller team than asked for splits the discs evenly.
        const auto first_of = [&](std::size_t t) { return team == threads ? split_.first(t) : d.size() * t / team; };
        sweep(thread, team, first_of, tallies_[thread]);
    }
    // The ranges move towards equal finishing times (a thread's evaluation of
    // the pairs reaching into its range counts).
    busy_s_.resize(threads);
    for (std::size_t t = 0; t < threads; ++t) busy_s_[t] = tallies_[t].finished_s - started_s;
    split_.rebalance(busy_s_);
    worst_move_sq_m2_ = 0.0;
    for (std::size_t t = 0; t < threads; ++t)
        worst_move_sq_m2_ = std::max(worst_move_sq_m2_, tallies_[t].worst_move_sq_m2);
    record_failures();
    sum_tool_loads();
    advance_tools_and_clock(world_, dt_s_, controls_.tools_frozen);
}

// One thread's share of a step: the discs [first, end) of range `thread`.
// Every pair is evaluated while both its discs are still where the step
// began, and a disc moves once all its pairs have been. A pair belongs to its
// first disc i, except one reaching into this range from an earlier one (i
// before `first`): the thread of j evaluates and keeps it, first thing, and
// then flags that it has (ready_). The thread of i waits for that flag before
// it takes the kept pairs into its last discs' sums; a thread never waits for
// an earlier one, so no barrier is needed. Then block by block: the block's
// pairs go through the law into the thread's ring (PairRing), and once they
// have, the block's discs have all their pairs there (those with lower discs
// came earlier), so each sums them (PairIncidence gives the order: body,
// pairs by the other disc, then walls and tools, as a plain serial loop
// would) and moves. Called inside the parallel region.
template <class FirstOf>
void ReferenceEngine::sweep(std::size_t thread, std::size_t team, const FirstOf& first_of, ThreadTally& tally) {
    const std::size_t first = first_of(thread), end = first_of(thread + 1);
    tally.failures.clear();
    tally.touching_pairs = 0;
    const Discs& d = world_.discs;
    const std::size_t span = list_.max_span();

    // A disc's record (disc_records.hpp) is copied before the first pair reaching it is evaluated.
    DiscRecords& records = disc_records_[thread];
    records.reserve(kMoveBlock + span + 1);
    std::size_t opened = first;
    const auto open_up_to = [&](std::size_t k_end) {
        const std::size_t to = std::max(opened, std::min(end, k_end));
        copy_disc_records(d, opened, to, records);
        opened = to;
    };
    PairRing& ring = pair_rings_[thread];
    ring.reserve(incidence_.ring_size());
    PairBlock& results = pair_blocks_[thread];
    // The pairs from discs before `first`, a tile at a time.
    const std::int32_t* second = list_.second_discs();
    alignas(64) std::int32_t reaching[PairBlock::kTile];
    std::size_t reach = 0;
    for (std::size_t p = list_.first_pair(first > span ? first - span : 0); p < list_.first_pair(first); ++p) {
        const auto j = static_cast<std::size_t>(second[p]);
        if (j < first || j >= end) continue;
        reaching[reach++] = static_cast<std::int32_t>(p);
        if (reach == PairBlock::kTile) keep_pairs(reaching, std::exchange(reach, 0), results, ring, tally);
    }
    keep_pairs(reaching, reach, results, ring, tally);
    ready_[thread].step.store(step_serial_, std::memory_order_release);
    // The later threads that evaluate pairs of this range's last discs.
    const auto wait_for_kept_pairs = [&] {
        std::uint64_t turns = 0;
        for (std::size_t t = thread + 1; t < team && first_of(t) < end + span; ++t)
            while (ready_[t].step.load(std::memory_order_acquire) != step_serial_) wait_a_turn(turns);
    };
    BlockLoads& loads = block_loads_[thread];
    const std::vector<std::int32_t>& near_rigid = rigid_.near_any();
    auto next_near_rigid = std::lower_bound(near_rigid.begin(), near_rigid.end(), static_cast<std::int32_t>(first));
    const PairForces* kept = nullptr;  // once pairs may reach past the end
    for (std::size_t block = first, block_end = 0; block < end; block = block_end) {
        block_end = std::min(end, (block / kMoveBlock + 1) * kMoveBlock);
        if (!kept && block_end + span > end) {  // from here on, discs may have pairs reaching past the end
            wait_for_kept_pairs();
            kept = &kept_;
        }
        open_up_to(block_end + span);
        const std::size_t block_pair = list_.first_pair(block), end_pair = list_.first_pair(block_end);
        evaluate_pair_block(laws_.soil, dt_s_, records, list_.intact().data(), list_, block_pair, end_pair, end,
                            thread + 1 < team ? kept : nullptr, ring, results);
        tally_block_pairs(block_pair, end_pair, results, tally);
        open_block_loads(d, block, block_end, controls_.gravity_m_per_s2, controls_.global_damping_per_s, loads);
        add_pair_sums(incidence_, ring, d.r_m.data(), block, block_end, implicit_damping_, loads);
        for (; next_near_rigid != near_rigid.end() && static_cast<std::size_t>(*next_near_rigid) < block_end;
             ++next_near_rigid) {
            const auto k = static_cast<std::size_t>(*next_near_rigid);
            LoadSum sum = loads.get(k);
            add_rigid_loads(k, sum);
            loads.set(k, sum);
        }
        tally.worst_move_sq_m2 = std::max(tally.worst_move_sq_m2, move_discs(block, block_end, loads));
    }
    tally.finished_s = omp_get_wtime();
}

// The touching pairs and the failures of the block's pairs [block_pair, end_pair).
void ReferenceEngine::tally_block_pairs(std::size_t block_pair, std::size_t end_pair, const PairBlock& results,
                                        ThreadTally& tally) const {
    tally.touching_pairs += static_cast<std::size_t>(results.touching_pairs);
    if (!results.any_failed) return;
    const std::int64_t* failed = results.failed.data();
    for (std::size_t q = 0; q < end_pair - block_pair; ++q)
        if (failed[q])
            tally.failures.push_back(
                {block_pair + q, list_.pairs()[block_pair + q].bond, static_cast<bonds::FailureMode>(failed[q])});
}

// The law for the m pairs pairs[q] (which reach this thread's discs from an
// earlier thread's), kept in kept_ for the thread of their first discs, and in
// this thread's ring for their second.
void ReferenceEngine::keep_pairs(const std::int32_t* pairs, std::size_t m, PairBlock& results, PairRing& ring,
                                 ThreadTally& tally) {
    if (m == 0) return;
    evaluate_listed_pairs(laws_.soil, dt_s_, world_.discs, list_.intact().data(), list_, pairs, m, results);
    tally.touching_pairs += static_cast<std::size_t>(results.touching_pairs);
    std::vector<double>* kept[kPairFields] = {&kept_.nx,   &kept_.ny,          &kept_.fn_N,
                                              &kept_.fs_N, &kept_.cn_Ns_per_m, &kept_.cs_Ns_per_m};
    for (std::size_t q = 0; q < m; ++q) {
        const auto p = static_cast<std::size_t>(pairs[q]);
        if (results.failed[q])
            tally.failures.push_back({p, list_.pairs()[p].bond, static_cast<bonds::FailureMode>(results.failed[q])});
        double* ours = ring[ring.slot(p)].field;
        for (int f = 0; f < kPairFields; ++f) ours[f] = (*kept[f])[p] = results.forces[f][q];
    }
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
            list_.intact()[f.pair] = 0;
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
                evaluate_rigid_contact(laws_.wall, d.velocity(k), d.w_rad_per_s[k], r, walls[w], Vec2{}, es, dt_s_);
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
        const std::optional<SurfaceContact> s = tool_boxes_[t].near(c, list_.largest_radius_m())
                                                    ? tool_surface(tool, c, r, rigid_.tool_pieces(t, slot))
                                                    : std::nullopt;
        if (!s) {
            tool_es_[t][k] = 0.0;
            continue;
        }
        const ContactOutcome o = evaluate_rigid_contact(laws_.tools[t], d.velocity(k), d.w_rad_per_s[k], r, *s,
                                                        tool.velocity_m_per_s, tool_es_[t][k], dt_s_);
        add_rigid_outcome(sum, implicit_damping_, o, r);
        share = {tool_reaction(c, r, *s, o, tool.offset_m), 1};
    }
}

double ReferenceEngine::move_discs(std::size_t first, std::size_t end, const BlockLoads& loads) {
    return keeps_disc_loads_ ? move_discs_keeping<true>(first, end, loads)
                             : move_discs_keeping<false>(first, end, loads);
}

// The semi-implicit update of discs [first, end) (a block) from their complete
// loads, several discs at a time; the update has no branch. Each lane does the
// scalar operations in the scalar order, so the bits are the same. Returns the
// largest squared move of these discs since the active pairs' refresh.
template <bool KeepLoads>
double ReferenceEngine::move_discs_keeping(std::size_t first, std::size_t end, const BlockLoads& loads) {
    const std::size_t n = end - first, o = first - loads.base;
    const double *fx = loads.fx_N + o, *fy = loads.fy_N + o, *torque = loads.torque_Nm + o;
    const double *xx = loads.xx + o, *xy = loads.xy + o, *yy = loads.yy + o;
    const double *xw = loads.xw + o, *yw = loads.yw + o, *ww = loads.ww + o;
    Discs& d = world_.discs;
    const double* m = d.m_kg.data() + first;
    const double* inertia = d.inertia_kgm2.data() + first;
    const std::uint8_t* prescribed = d.prescribed.data() + first;
    double *vx = d.vx_m_per_s.data() + first, *vy = d.vy_m_per_s.data() + first, *w = d.w_rad_per_s.data() + first;
    double *x = d.x_m.data() + first, *y = d.y_m.data() + first, *angle = d.angle_rad.data() + first;
    double *fx_out = d.fx_N.data() + first, *fy_out = d.fy_N.data() + first, *torque_out = d.torque_Nm.data() + first;
    const double *x0 = list_.x_at_refresh() + first, *y0 = list_.y_at_refresh() + first;
    const double dt = dt_s_;
    double worst_sq = 0.0;
    // The held flags widened first: bytes in the loop below would make GCC run it 64 discs at a time, and spill.
    alignas(64) std::int64_t held_flag[kMoveBlock];
    for (std::size_t b = 0; b < n; ++b) held_flag[b] = prescribed[b];
#pragma omp simd reduction(max : worst_sq)
    for (std::size_t b = 0; b < n; ++b) {
        const bonds::DampingMatrix damping{xx[b], xy[b], yy[b], xw[b], yw[b], ww[b]};
        const bonds::VelocityIncrement du =
            bonds::implicit_increment(m[b], inertia[b], damping, fx[b], fy[b], torque[b], dt);
        if constexpr (KeepLoads) fx_out[b] = fx[b], fy_out[b] = fy[b], torque_out[b] = torque[b];  // for observers
        const bool held = held_flag[b] != 0;                                                       // keeps its velocity
        // The new velocities and places from registers: reading them back from their (masked) stores stalls.
        const double vx_b = held ? vx[b] : vx[b] + du.dvx_m_per_s;
        const double vy_b = held ? vy[b] : vy[b] + du.dvy_m_per_s;
        const double w_b = held ? w[b] : w[b] + du.dw_rad_per_s;
        const double x_b = x[b] + dt * vx_b, y_b = y[b] + dt * vy_b;
        vx[b] = vx_b, vy[b] = vy_b, w[b] = w_b;
        x[b] = x_b, y[b] = y_b;
        angle[b] += dt * w_b;
        const double mx = x_b - x0[b], my = y_b - y0[b];
        worst_sq = std::max(worst_sq, mx * mx + my * my);
    }
    return worst_sq;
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

void ReferenceEngine::set_controls(const StepControls& controls) {
    controls_ = controls;
    laws_ = contact_laws(scenario_, world_.tools, controls.uniform_friction_deg);
}

std::vector<PairSpring> ReferenceEngine::pair_springs() const {
    std::vector<PairSpring> springs;
    for (std::size_t p = 0; p < list_.pairs().size(); ++p)
        if (const double es = list_.springs_N()[p]; es != 0.0 || std::signbit(es))
            springs.push_back({list_.pairs()[p].i, list_.pairs()[p].j, es});
    return springs;
}

World ReferenceEngine::take_world() {
    bonds::BondTable& table = world_.bonds;
    // A bond missing from the active pairs has separated: its spring is zero.
    for (std::size_t b = 0; b < table.size(); ++b) table.set_shear_spring_N(static_cast<std::int32_t>(b), 0.0);
    for (std::size_t p = 0; p < list_.pairs().size(); ++p)
        if (const std::int32_t bond = list_.pairs()[p].bond; bond >= 0)
            table.set_shear_spring_N(bond, list_.springs_N()[p]);
    return std::move(world_);
}

std::optional<ContactHistory> ReferenceEngine::contact_history() const {
    return ContactHistory{pair_springs(), wall_es_, tool_es_};
}

void ReferenceEngine::restore_contact_history(const ContactHistory& history) {
    check_contact_history(history, wall_es_.size(), tool_es_.size(), world_.discs.size());
    list_.restore_springs(world_.discs, world_.bonds, history.pairs);
    active_pairs_changed();
    wall_es_ = history.walls_N;
    tool_es_ = history.tools_N;
}

nlohmann::json ReferenceEngine::details() const {
    return {{"neighbour_list_builds", list_.builds()},
            {"active_pair_refreshes", list_.refreshes()},
            {"tool_list_builds", rigid_.tool_builds()},
            {"listed_pairs", list_.listed_pairs().size()},
            {"active_pairs", list_.pairs().size()},
            {"thread_first_discs",
             [&] {
                 std::vector<std::size_t> first;
                 for (std::size_t t = 0; t < split_.threads(); ++t) first.push_back(split_.first(t));
                 return first;
             }()},
            {"verlet_skin_m", list_.skin_m()},
            {"active_skin_m", list_.active_skin_m()},
            // The window the rings hold: the farthest a pair reaches, in discs, and the pair ring's size.
            {"max_span_discs", list_.max_span()},
            {"pair_ring_slots", incidence_.ring_size()},
            {"discs_near_walls_or_tools", rigid_.near_any().size()},
            {"damping_scheme", implicit_damping_ ? "implicit_per_disc" : "explicit_paper"}};
}

}  // namespace soilbin::reference
