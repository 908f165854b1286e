#include "compare/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace soilbin {

namespace {

Metric within(std::string name, std::string unit, double ref, double b2d, double tolerance, std::string rule) {
    Metric m{std::move(name), std::move(unit), ref, b2d, b2d - ref, tolerance, std::move(rule), false};
    m.pass = std::fabs(m.difference) <= tolerance;
    return m;
}

// |difference| within rel * |reference|.
Metric relative(std::string name, std::string unit, double ref, double b2d, double rel) {
    return within(std::move(name), std::move(unit), ref, b2d, rel * std::fabs(ref),
                  "|box2d - reference| <= " + std::to_string(rel) + " x |reference|");
}

}  // namespace

double rms_relative_difference(const std::vector<double>& ref, const std::vector<double>& other) {
    const std::size_t n = std::min(ref.size(), other.size());
    double diff_sq = 0.0, ref_sq = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        diff_sq += (other[k] - ref[k]) * (other[k] - ref[k]);
        ref_sq += ref[k] * ref[k];
    }
    return ref_sq > 0.0 ? std::sqrt(diff_sq / ref_sq) : 0.0;
}

double rms_distance_m(const Discs& a, const Discs& b) {
    double sum = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const double dx = a.x_m[k] - b.x_m[k], dy = a.y_m[k] - b.y_m[k];
        sum += dx * dx + dy * dy;
    }
    return a.size() ? std::sqrt(sum / static_cast<double>(a.size())) : 0.0;
}

double broken_map_overlap(const Discs& initial, const bonds::BondTable& a, const bonds::BondTable& b, double cell_m) {
    struct Cell {
        double total = 0, broken_a = 0, broken_b = 0;
    };
    std::map<std::pair<long, long>, Cell> cells;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const auto bond = static_cast<std::int32_t>(k);
        const Vec2 mid = 0.5 * (initial.position(a.first(bond)) + initial.position(a.second(bond)));
        Cell& c = cells[{std::lround(std::floor(mid.x / cell_m)), std::lround(std::floor(mid.y / cell_m))}];
        c.total += 1;
        c.broken_a += a.intact(bond) ? 0 : 1;
        c.broken_b += b.intact(bond) ? 0 : 1;
    }
    double lower = 0.0, upper = 0.0;
    for (const auto& [key, c] : cells) {
        lower += std::min(c.broken_a, c.broken_b) / c.total;
        upper += std::max(c.broken_a, c.broken_b) / c.total;
    }
    return upper > 0.0 ? lower / upper : 1.0;
}

std::vector<Metric> compare_runs(const Scenario& s, const EngineRun& ref, const EngineRun& b2d, const Discs& initial) {
    const CompareTolerances& tol = s.compare;
    const World& wr = ref.engine->world();
    const World& wb = b2d.engine->world();
    std::vector<Metric> metrics;
    using bonds::FailureMode;
    for (const FailureMode mode : {FailureMode::tensile, FailureMode::shear_compression, FailureMode::shear_tension}) {
        const auto r = static_cast<double>(wr.bonds.broken_count(mode));
        const auto b = static_cast<double>(wb.bonds.broken_count(mode));
        metrics.push_back(within("bonds_broken." + std::string(bonds::failure_mode_name(mode)), "bonds", r, b,
                                 std::max(tol.bonds_broken_abs, tol.bonds_broken_rel * r),
                                 "|difference| <= max(" + std::to_string(tol.bonds_broken_abs) + ", " +
                                     std::to_string(tol.bonds_broken_rel) + " x reference)"));
    }
    const double first_r = wr.bonds.first_failure_time_s(), first_b = wb.bonds.first_failure_time_s();
    Metric first = within("first_failure_time", "s", first_r, first_b, tol.first_failure_s,
                          "|difference| <= tolerance (both negative: no failure)");
    if ((first_r < 0) != (first_b < 0)) first.pass = false;
    metrics.push_back(first);
    for (std::size_t t = 0; t < wr.tools.size(); ++t) {
        const std::string& name = wr.tools[t].settings.name;
        metrics.push_back(relative("tools." + name + ".peak_force", "N", wr.tools[t].peak_force_N,
                                   wb.tools[t].peak_force_N, tol.peak_force_rel));
        metrics.push_back(relative("tools." + name + ".work_on_soil", "J", wr.tools[t].work_on_soil_J,
                                   wb.tools[t].work_on_soil_J, tol.work_rel));
    }
    const double ke = rms_relative_difference(ref.timeseries.kinetic_energies_J(), b2d.timeseries.kinetic_energies_J());
    metrics.push_back(within("kinetic_energy_history", "-", 0.0, ke, tol.kinetic_energy_rel,
                             "RMS(box2d - reference) / RMS(reference) over the timeseries"));
    metrics.push_back(within("final_positions_rms", "m", 0.0, rms_distance_m(wr.discs, wb.discs), tol.positions_rms_m,
                             "RMS over discs of the distance between the two final positions"));
    const double overlap = broken_map_overlap(initial, wr.bonds, wb.bonds, tol.map_cell_m);
    Metric map{"broken_bond_map_overlap",
               "-",
               1.0,
               overlap,
               overlap - 1.0,
               1.0 - tol.broken_map_overlap,
               "sum(min) / sum(max) of the broken fraction per " + std::to_string(tol.map_cell_m) + " m cell",
               overlap >= tol.broken_map_overlap};
    metrics.push_back(map);
    return metrics;
}

nlohmann::json metric_json(const Metric& m) {
    return {{"name", m.name},
            {"unit", m.unit},
            {"reference", m.reference},
            {"box2d", m.box2d},
            {"difference", m.difference},
            {"tolerance", m.tolerance},
            {"rule", m.rule},
            {"pass", m.pass}};
}

}  // namespace soilbin
