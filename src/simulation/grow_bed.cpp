#include "simulation/grow_bed.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "engines/common/close_pairs.hpp"
#include "engines/engine.hpp"

namespace soilbin {

namespace {

// A stage grows every radius by this share of its full value: the overlaps a
// stage adds (twice that of the radius, ~50 um for a 7 mm disc) are pushed
// apart within the stage's steps, and no disc is shot out.
constexpr double kStageGrowth = 0.01;

// The dashpot to ground while growing, per step: a free disc loses its speed
// within about a hundred steps (a stage's length in the paper bed), so that
// discs pushed apart do not fly, while a jammed column can still lift as a
// whole (heavier damping holds each disc back and builds overlaps instead).
constexpr double kGrowthDamping_steps = 0.01;

void set_radii(Discs& d, const PackingSettings& p, double ratio) {
    for (std::size_t k = 0; k < d.size(); ++k) {
        const double r_full = 0.5 * p.diameters_m[d.type[k]];
        d.r_m[k] = ratio * r_full;
        d.inertia_kgm2[k] = 0.5 * d.m_kg[k] * r_full * r_full;
        d.vx_m_per_s[k] = d.vy_m_per_s[k] = d.w_rad_per_s[k] = 0.0;
    }
}

// An engine on `world` as growth steps it: no gravity, the settling
// friction, the growth's dashpot, no tools moving.
std::unique_ptr<Engine> growth_engine(const Scenario& s, World world, std::string_view engine_name) {
    std::unique_ptr<Engine> engine = make_engine(engine_name, s, std::move(world));
    StepControls growth;
    growth.gravity_m_per_s2 = 0.0;
    growth.global_damping_per_s = kGrowthDamping_steps / s.run.dt_s;
    growth.uniform_friction_deg = s.packing.settle_friction_deg;
    growth.tools_frozen = true;
    engine->set_controls(growth);
    return engine;
}

}  // namespace

World grow_bed(const Scenario& s, World world, std::string_view engine_name, std::int64_t& steps, Progress& progress) {
    const PackingSettings& p = s.packing;
    const double start = p.grow_start_ratio;
    const int stages = std::max(1, static_cast<int>(std::ceil((1.0 - start) / kStageGrowth)));
    const auto total_steps = static_cast<std::int64_t>(std::ceil(p.grow_s / s.run.dt_s));
    const std::int64_t steps_per_stage = std::max<std::int64_t>(1, total_steps / stages);
    for (int stage = 1; stage <= stages; ++stage) {
        set_radii(world.discs, p, start + (1.0 - start) * stage / stages);
        const auto engine = growth_engine(s, std::move(world), engine_name);
        for (std::int64_t k = 0; k < steps_per_stage; ++k) {
            engine->step();
            ++steps;
            progress.update("grow", steps * s.run.dt_s, 2 * stages * steps_per_stage * s.run.dt_s, steps,
                            engine->world());
        }
        world = engine->take_world();
    }
    // At full size, the last stage's overlaps are let out before gravity acts
    // (so that no disc is shot out by a spring loaded at rest): until none is
    // over 10 um, or for as long again as the growth took.
    const auto engine = growth_engine(s, std::move(world), engine_name);
    constexpr double kRelaxedOverlap_m = 1e-5;
    constexpr int kCheckEvery = 20;
    for (std::int64_t k = 0; k < stages * steps_per_stage; ++k) {
        if (k % kCheckEvery == 0 && max_overlap_m(engine->world().discs) <= kRelaxedOverlap_m) break;
        engine->step();
        ++steps;
        progress.update("grow", steps * s.run.dt_s, 2 * stages * steps_per_stage * s.run.dt_s, steps, engine->world());
    }
    world = engine->take_world();
    set_radii(world.discs, p, 1.0);
    return world;
}

}  // namespace soilbin
