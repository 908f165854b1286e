#include "observers/summary_json.hpp"

#include "metrics/bed_fabric.hpp"
#include "scenario/derived.hpp"

namespace soilbin {

nlohmann::json packing_json(const Scenario& s, const PackingReport& packing, double settle_wall_time_s) {
    return {{"initial_discs", packing.initial_discs},
            {"trimmed_discs", packing.trimmed_discs},
            {"carved_discs", packing.carved_discs},
            {"initial_max_overlap_m", packing.initial_max_overlap_m},
            {"relax_steps", packing.relax_steps},
            {"settle_time_s", packing.settle_time_s},
            {"settle_steps", packing.settle_steps},
            {"settle_wall_time_s", settle_wall_time_s},
            {"grow_steps", packing.grow_steps},
            {"settled", packing.settled},
            {"settle_ke_per_disc_target_J", s.packing.settle_ke_per_disc_J},
            {"ke_per_disc_at_bonding_J", packing.ke_per_disc_at_bonding_J},
            {"surface_top_m", packing.surface_top_m}};
}

nlohmann::json summary_json(const Scenario& s, const Engine& engine, const PackingReport& packing,
                            const TimeseriesRecorder& timeseries, const RunTiming& timing,
                            const metrics::Fabric& initial_fabric) {
    using bonds::FailureMode;
    const World& w = engine.world();
    const double particle_steps =
        static_cast<double>(w.discs.size()) * static_cast<double>(w.step - timing.steps_before);
    nlohmann::json tools = nlohmann::json::array();
    for (const Tool& tool : w.tools) {
        tools.push_back({{"name", tool.settings.name},
                         {"peak_force_N", tool.peak_force_N},
                         {"peak_abs_fx_N", tool.peak_abs_force_N.x},
                         {"peak_abs_fy_N", tool.peak_abs_force_N.y},
                         {"work_on_soil_J", tool.work_on_soil_J}});
    }
    const double first_failure = w.bonds.first_failure_time_s();
    return {
        {"scenario", s.name},
        {"engine", engine.name()},
        {"elements", w.discs.size()},
        {"bonds_initial", w.bonds.size()},
        {"bonds_intact", w.bonds.intact_count()},
        {"bonds_broken",
         {{"tensile", w.bonds.broken_count(FailureMode::tensile)},
          {"shear_compression", w.bonds.broken_count(FailureMode::shear_compression)},
          {"shear_tension", w.bonds.broken_count(FailureMode::shear_tension)}}},
        {"first_failure_time_s", first_failure >= 0.0 ? nlohmann::json(first_failure) : nlohmann::json(nullptr)},
        {"steps", w.step},
        {"dt_s", s.run.dt_s},
        {"simulated_time_s", w.time_s},
        {"wall_time_s", timing.wall_time_s},
        {"particle_steps_per_second", timing.wall_time_s > 0 ? particle_steps / timing.wall_time_s : 0.0},
        {"threads", timing.threads},
        {"kinetic_energy_peak_J", timeseries.peak_kinetic_energy_J()},
        {"kinetic_energy_final_J", timeseries.last_kinetic_energy_J()},
        {"tools", tools},
        {"packing", packing_json(s, packing, timing.settle_wall_time_s)},
        {"fabric", metrics::fabric_summary(initial_fabric, metrics::intact_bond_fabric(w))},
        {"engine_details", engine.details()},
    };
}

}  // namespace soilbin
