#include "simulation/prepare_packing.hpp"

#include <algorithm>
#include <cmath>

#include "engines/common/close_pairs.hpp"
#include "engines/engine.hpp"
#include "packing/packing.hpp"
#include "packing/strip_order.hpp"
#include "scenario/toml_reader.hpp"
#include "simulation/grow_bed.hpp"

namespace soilbin {

namespace {

// Lattice overlaps (two large discs on a lattice finer than their diameter)
// are pushed apart without gravity and with heavy damping before the bed is
// allowed to fall, so that no disc is shot out by a spring loaded at rest.
// Relaxed means no overlap above 10 um: a 9 N spring, about what the weight
// of the bed puts on a contact near the floor (0.4 m of discs: ~15 N).
constexpr double kRelaxedOverlap_m = 1e-5;

// The controls of settling: gravity, the tools held, the given friction for all or the scenario's own.
StepControls settling(const Scenario& s, double damping_per_s, std::optional<double> friction_deg) {
    StepControls c = StepControls::of_run(s);
    c.global_damping_per_s = damping_per_s;
    c.tools_frozen = true;
    c.uniform_friction_deg = friction_deg;
    return c;
}

void relax_overlaps(Engine& engine, const Scenario& s, PackingReport& report, Progress& progress) {
    StepControls relax = settling(s, 0.5 / s.run.dt_s, std::nullopt);
    relax.gravity_m_per_s2 = 0.0;
    engine.set_controls(relax);
    const int max_steps = 20000, check_every = 20;
    for (int k = 0; k < max_steps && (k % check_every != 0 || max_overlap_m(engine.world().discs) > kRelaxedOverlap_m);
         ++k) {
        engine.step();
        ++report.relax_steps;
        progress.update("relax", k * s.run.dt_s, max_steps * s.run.dt_s, k, engine.world());
    }
}

// Steps with damping to ground until the mean kinetic energy falls below the
// threshold (checked after a quarter of the allowed time, so that a bed at
// rest before it starts falling is not mistaken for a settled one). Returns
// whether it did.
bool settle(Engine& engine, const Scenario& s, double max_time_s, std::optional<double> friction_deg,
            PackingReport& report, Progress& progress) {
    const PackingSettings& p = s.packing;
    engine.set_controls(settling(s, p.settle_damping_per_s, friction_deg));
    const auto max_steps = static_cast<std::int64_t>(std::ceil(max_time_s / s.run.dt_s));
    if (max_steps == 0) return true;  // nothing asked to settle: the bed is taken as it is
    const std::int64_t min_steps = max_steps / 4;
    const double n = static_cast<double>(std::max<std::size_t>(1, engine.world().discs.size()));
    for (std::int64_t k = 0; k < max_steps; ++k) {
        engine.step();
        ++report.settle_steps;
        report.settle_time_s += s.run.dt_s;
        progress.update("settle", (k + 1) * s.run.dt_s, max_time_s, report.settle_steps, engine.world());
        if (k >= min_steps && k % 100 == 0 && kinetic_energy_J(engine.world().discs) / n < p.settle_ke_per_disc_J)
            return true;
    }
    return false;
}

// Keeps the discs that lie wholly below y = 0, the initial soil surface.
std::size_t trim_to_surface(Discs& discs) {
    std::vector<bool> keep(discs.size());
    std::size_t removed = 0;
    for (std::size_t k = 0; k < discs.size(); ++k) {
        keep[k] = discs.y_m[k] + discs.r_m[k] <= 0.0;
        removed += keep[k] ? 0 : 1;
    }
    discs.keep_only(keep);
    return removed;
}

// Every disc starts the run at rest, but for prescribed ones, which keep their velocity.
void come_to_rest(Discs& d) {
    for (std::size_t k = 0; k < d.size(); ++k) {
        if (d.prescribed[k]) continue;
        d.vx_m_per_s[k] = d.vy_m_per_s[k] = d.w_rad_per_s[k] = 0.0;
    }
}

}  // namespace

PreparedPacking prepare_packing(const Scenario& s, Progress& progress, std::string_view engine_name) {
    PreparedPacking prepared;
    PackingReport& report = prepared.report;
    World world;
    world.discs = initial_packing(s);
    report.initial_discs = world.discs.size();
    if (s.packing.kind == PackingKind::grown)
        world = grow_bed(s, std::move(world), engine_name, report.grow_steps, progress);
    const bool generated = s.packing.kind != PackingKind::file;
    // A generated bed is numbered strip by strip (packing/strip_order.hpp),
    // and again once it has settled; a file's discs keep the file's order.
    if (generated) order_in_strips(world.discs, strip_width_m(world.discs));
    // A generated bed is deposited without the tools, as the field's soil was
    // there before the shanks: deposited around them, the soil in a pocket
    // beside a shank could not level with the rest.
    if (!generated) world.tools = tools_at_start(s);

    report.initial_max_overlap_m = max_overlap_m(world.discs);
    // Each stage below sets its own controls (relax_overlaps, settle) before it steps.
    std::unique_ptr<Engine> engine = make_engine(engine_name, s, std::move(world));
    if (generated) {
        // A grown bed is relaxed as it grows; a lattice's overlaps (two large
        // discs side by side) are pushed apart here.
        if (s.packing.kind != PackingKind::grown) relax_overlaps(*engine, s, report, progress);
        // Deposit with the settling friction (dense), then cut the tools in
        // and settle to rest with the scenario's own friction, which also
        // stops the bed sloshing.
        settle(*engine, s, s.packing.settle_s, s.packing.settle_friction_deg, report, progress);
        world = engine->take_world();
        report.trimmed_discs = trim_to_surface(world.discs);
        world.tools = tools_at_start(s);
        report.carved_discs = remove_discs_in_tools(world.discs, world.tools);
        order_in_strips(world.discs, strip_width_m(world.discs));
        engine = make_engine(engine_name, s, std::move(world));
        report.settled = settle(*engine, s, 0.5 * s.packing.settle_s, std::nullopt, report, progress);
    } else if (s.packing.settle_s > 0.0) {
        report.settled = settle(*engine, s, s.packing.settle_s, std::nullopt, report, progress);
    } else {
        report.settled = true;  // nothing asked to settle: the file's bed is taken as it is
    }
    const Discs& settled = engine->world().discs;
    report.ke_per_disc_at_bonding_J =
        kinetic_energy_J(settled) / static_cast<double>(std::max<std::size_t>(1, settled.size()));
    if (!report.settled)
        progress.warning("settling reached its time limit before the bed came to rest: " +
                         number_text(report.ke_per_disc_at_bonding_J) +
                         " J per disc against packing.settle_ke_per_disc_J = " +
                         number_text(s.packing.settle_ke_per_disc_J) + " J (raise packing.settle_s)");
    const std::vector<PairSpring> springs = engine->pair_springs();
    prepared.world = engine->take_world();
    World& w = prepared.world;
    report.bonds_installed = install_bonds(w, springs);
    come_to_rest(w.discs);
    w.tools = tools_at_start(s);
    w.time_s = 0.0;
    w.step = 0;
    report.surface_top_m = -s.bin.depth_m;
    for (std::size_t k = 0; k < w.discs.size(); ++k)
        report.surface_top_m = std::max(report.surface_top_m, w.discs.y_m[k] + w.discs.r_m[k]);
    const double d_max_m = *std::max_element(s.packing.diameters_m.begin(), s.packing.diameters_m.end());
    if (generated && report.surface_top_m < -d_max_m)
        progress.warning("the settled bed's highest disc top is " + number_text(-report.surface_top_m) +
                         " m below the surface y = 0: too few discs to fill the bin (raise packing.fill_height_m)");
    progress.message("packing: " + std::to_string(w.discs.size()) + " discs, " +
                     std::to_string(report.bonds_installed) + " bonds installed after " +
                     std::to_string(report.settle_time_s) + " s of settling");
    return prepared;
}

}  // namespace soilbin
