#include "compare/compare_ensembles.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "compare/ensemble_rule.hpp"
#include "compare/metrics.hpp"
#include "compare/rebound.hpp"
#include "observers/atomic_file.hpp"
#include "observers/frames_reader.hpp"
#include "pictures/render_results.hpp"
#include "simulation/prepare_packing.hpp"
#include "simulation/run_simulation.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

// A statistic of one run, before the runs are set side by side.
struct RunValue {
    std::string name, unit;
    double value;
    Floor floor;
};

// The paper's figures of one run and the engines' own bookkeeping. Floors:
// 5 bonds, 1 ms, 1 % of forces and work, one 1 cm cell of zone, 0.5 mm of
// heave, 1 degree: the differences float rounding alone makes where the
// chaos leaves a statistic alone.
std::vector<RunValue> run_values(const EngineRun& run) {
    const World& w = run.engine->world();
    std::vector<RunValue> values;
    using bonds::FailureMode;
    for (const FailureMode mode : {FailureMode::tensile, FailureMode::shear_compression, FailureMode::shear_tension})
        values.push_back({"bonds_broken." + std::string(bonds::failure_mode_name(mode)),
                          "bonds",
                          static_cast<double>(w.bonds.broken_count(mode)),
                          {5.0, 0.01}});
    values.push_back({"first_failure_time", "s", w.bonds.first_failure_time_s(), {0.001, 0.0}});
    values.push_back({"kinetic_energy_peak", "J", run.timeseries.peak_kinetic_energy_J(), {0.0, 0.02}});
    for (const Tool& tool : w.tools) {
        const std::string name = "tools." + tool.settings.name;
        values.push_back({name + ".peak_force", "N", tool.peak_force_N, {0.0, 0.01}});
        values.push_back({name + ".work_on_soil", "J", tool.work_on_soil_J, {0.0, 0.01}});
    }
    const nlohmann::json& m = run.summary["metrics"];
    const auto per_tool = [&](const char* list, const char* key, const std::string& stat, const char* unit, Floor f) {
        if (!m.contains(list)) return;
        for (const auto& entry : m[list])
            if (entry.contains(key) && entry[key].is_number())
                values.push_back(
                    {"tools." + entry["tool"].get<std::string>() + "." + stat, unit, entry[key].get<double>(), f});
    };
    per_tool("failure_zones", "area_m2", "failure_zone_area", "m^2", {1e-4, 0.01});
    per_tool("surface_heave_m", "max_m", "surface_heave_max", "m", {5e-4, 0.01});
    per_tool("loosening", "porosity_increase", "porosity_increase", "-", {0.0, 0.02});
    per_tool("failure_plane_angle_deg", "enclosing_deg", "enclosing_angle", "deg", {1.0, 0.0});
    return values;
}

// Statistics gathered by name over the members of both ensembles.
class Gathered {
public:
    void add(const std::vector<RunValue>& values, bool box2d) {
        for (const RunValue& v : values) {
            auto [at, fresh] = index_.try_emplace(v.name, stats_.size());
            if (fresh) stats_.push_back({v.name, v.unit, {}, {}, v.floor});
            EnsembleStatistic& s = stats_[at->second];
            (box2d ? s.box2d : s.reference).push_back(v.value);
        }
    }
    std::vector<EnsembleStatistic>& stats() { return stats_; }

private:
    std::map<std::string, std::size_t> index_;
    std::vector<EnsembleStatistic> stats_;
};

// A comparison between two runs, over every pair within the reference
// ensemble and every (box2d, reference) pair.
template <class Between>
EnsembleStatistic pairwise(std::string name, std::string unit, const std::vector<EngineRun>& ref,
                           const std::vector<EngineRun>& b2d, Floor floor, Sided sided, const Between& between) {
    EnsembleStatistic s{std::move(name), std::move(unit), {}, {}, floor, sided};
    for (std::size_t a = 0; a < ref.size(); ++a)
        for (std::size_t b = a + 1; b < ref.size(); ++b) s.reference.push_back(between(ref[a], ref[b]));
    for (const EngineRun& h : b2d)
        for (const EngineRun& r : ref) s.box2d.push_back(between(r, h));
    return s;
}

std::string format_spread(const Spread& s) {
    char text[96];
    if (s.n > 1)
        std::snprintf(text, sizeof text, "%.4g +/- %.2g (n %zu)", s.mean, s.sd, s.n);
    else
        std::snprintf(text, sizeof text, "%.4g", s.mean);
    return text;
}

}  // namespace

World perturbed_start(const World& bed, std::uint64_t member, double amplitude_m) {
    World w = bed;
    for (std::size_t k = 0; k < w.discs.size(); ++k) {
        const auto draw = [&](std::uint64_t axis) {  // uniform in [-1, 1)
            const std::uint64_t bits = splitmix64(member * 0x100000001b3ULL + 2 * k + axis);
            return 2.0 * static_cast<double>(bits >> 11) * 0x1.0p-53 - 1.0;
        };
        w.discs.x_m[k] += amplitude_m * draw(0);
        w.discs.y_m[k] += amplitude_m * draw(1);
    }
    return w;
}

double parting_time_s(const std::vector<fs::path>& runs, double threshold_m) {
    std::vector<FramesReader> frames;
    for (const fs::path& run : runs) frames.emplace_back(run);
    std::size_t common = frames.empty() ? 0 : frames[0].frames();
    for (const FramesReader& f : frames) common = std::min(common, f.frames());
    for (std::size_t f = 0; f < common; ++f) {
        double sum = 0.0;
        std::size_t pairs = 0;
        for (std::size_t a = 0; a < frames.size(); ++a)
            for (std::size_t b = a + 1; b < frames.size(); ++b, ++pairs) {
                double sq = 0.0;
                for (std::size_t k = 0; k < frames[a].discs(); ++k) {
                    const Vec2 d = frames[a].position_m(f, k) - frames[b].position_m(f, k);
                    sq += dot(d, d);
                }
                sum += std::sqrt(sq / static_cast<double>(frames[a].discs()));
            }
        if (pairs > 0 && sum / static_cast<double>(pairs) > threshold_m) return frames[0].times_s()[f];
    }
    return -1.0;
}

CompareResult compare_ensembles(const Scenario& ref_given, const Scenario& b2d_given, const CompareOptions& options,
                                const EnsembleOptions& ensemble, const EngineFactory& box2d_factory) {
    if (ensemble.reference_members < 2 || ensemble.box2d_members < 1)
        throw std::invalid_argument("--seeds must be at least 2 (an sd needs two runs) and --box2d-seeds at least 1");
    // The horizon is measured on the runs' frames: a scenario without them gets 100 a run.
    Scenario ref_s = ref_given, b2d_s = b2d_given;
    for (Scenario* s : {&ref_s, &b2d_s})
        if (s->run.frames_every_s <= 0.0) s->run.frames_every_s = s->run.duration_s / 100.0;

    omp_set_num_threads(options.threads);
    Progress progress(options.show_progress);
    RunOptions run_options;
    double settle_wall_time_s = 0.0;
    const PreparedPacking prepared = prepared_bed(ref_s, run_options, progress, settle_wall_time_s);

    run_options.threads = options.threads;
    run_options.show_progress = options.show_progress;
    std::vector<EngineRun> ref, b2d;
    std::vector<fs::path> ref_dirs;
    const auto n = static_cast<std::size_t>(ensemble.reference_members);
    const auto m = static_cast<std::size_t>(ensemble.box2d_members);
    for (std::size_t member = 1; member <= n; ++member) {
        progress.message("compare: reference member " + std::to_string(member) + " of " + std::to_string(n));
        run_options.out_dir = options.out_dir / ("reference-" + std::to_string(member));
        run_options.resolved_scenario_toml = options.reference_scenario_toml;
        ref_dirs.push_back(run_options.out_dir);
        World start = perturbed_start(prepared.world, member, kStartPerturbation_m);
        ref.push_back(run_prepared(ref_s, make_engine("reference", ref_s, std::move(start)), prepared.report,
                                   settle_wall_time_s, run_options, progress));
    }
    for (std::size_t member = 1; member <= m; ++member) {
        progress.message("compare: box2d member " + std::to_string(member) + " of " + std::to_string(m));
        run_options.out_dir = options.out_dir / (m == 1 ? std::string("box2d") : "box2d-" + std::to_string(member));
        run_options.resolved_scenario_toml = options.box2d_scenario_toml;
        // One member runs the bed as it is (Box2D rounds it to float); more are perturbed as the reference's are.
        World start = m == 1 ? prepared.world : perturbed_start(prepared.world, 1000 + member, kStartPerturbation_m);
        b2d.push_back(run_prepared(b2d_s, box2d_engine_for(b2d_s, std::move(start), box2d_factory), prepared.report,
                                   settle_wall_time_s, run_options, progress));
    }

    Gathered gathered;
    for (const EngineRun& r : ref) gathered.add(run_values(r), false);
    for (const EngineRun& r : b2d) gathered.add(run_values(r), true);
    std::vector<EnsembleStatistic> stats = std::move(gathered.stats());
    // A figure some runs do not define (no failure plane found, say) is shown, not judged.
    for (EnsembleStatistic& st : stats)
        if (st.reference.size() != n || st.box2d.size() != m) st.verdict = false;
    const Discs& initial = prepared.world.discs;
    const double cell_m = ref_s.compare.map_cell_m;
    stats.push_back(pairwise("broken_bond_map_overlap", "-", ref, b2d, {0.02, 0.0}, Sided::higher_is_better,
                             [&](const EngineRun& a, const EngineRun& b) {
                                 return broken_map_overlap(initial, a.engine->world().bonds, b.engine->world().bonds,
                                                           cell_m);
                             }));
    // Trajectories: lower is better (a hybrid farther from the members than they are from each other fails).
    double mean_radius_m = 0.0;
    for (const double r : initial.r_m) mean_radius_m += r / static_cast<double>(initial.size());
    const double parting_threshold_m = 0.1 * mean_radius_m;
    const double horizon_s = parting_time_s(ref_dirs, parting_threshold_m);
    const bool parted = horizon_s >= 0.0;
    stats.push_back(pairwise("final_positions_rms", "m", ref, b2d, {1e-4, 0.0}, Sided::lower_is_better,
                             [](const EngineRun& a, const EngineRun& b) {
                                 return rms_distance_m(a.engine->world().discs, b.engine->world().discs);
                             }));
    stats.push_back(pairwise("kinetic_energy_history", "-", ref, b2d, {0.02, 0.0}, Sided::lower_is_better,
                             [](const EngineRun& a, const EngineRun& b) {
                                 return rms_relative_difference(a.timeseries.kinetic_energies_J(),
                                                                b.timeseries.kinetic_energies_J());
                             }));
    if (parted) stats[stats.size() - 1].verdict = stats[stats.size() - 2].verdict = false;
    // Not chaotic: one run each, the same to float rounding (floor: 0.005 and 1 %).
    stats.push_back({"micro.rebound_restitution",
                     "-",
                     {rebound_restitution(ref_s, "reference")},
                     {rebound_restitution(b2d_s, "box2d", box2d_factory)},
                     {0.005, 0.01}});

    const auto judged = static_cast<std::size_t>(
        std::count_if(stats.begin(), stats.end(), [](const EnsembleStatistic& s) { return s.verdict; }));
    const double k = spread_multiplier(n, judged);
    CompareResult result;
    result.pass = true;
    nlohmann::json list = nlohmann::json::array();
    std::string rows;
    for (const EnsembleStatistic& s : stats) {
        const EnsembleVerdict v = judge(s, k);
        if (s.verdict) result.pass = result.pass && v.pass;
        const std::string verdict = !s.verdict ? "info" : v.pass ? "pass" : "FAIL";
        const auto spread_json = [](const Spread& sp) {
            return nlohmann::json{{"mean", sp.mean}, {"sd", sp.sd}, {"n", sp.n}};
        };
        list.push_back({{"name", s.name},
                        {"unit", s.unit},
                        {"reference", spread_json(v.reference)},
                        {"box2d", spread_json(v.box2d)},
                        {"difference", v.difference},
                        {"tolerance", v.tolerance},
                        {"sided", s.sided == Sided::both               ? "both"
                                  : s.sided == Sided::higher_is_better ? "higher_is_better"
                                                                       : "lower_is_better"},
                        {"verdict", verdict},
                        {"pass", !s.verdict || v.pass}});
        char row[512];
        std::snprintf(row, sizeof row, "| %s | %s | %s | %s | %.3g | %.3g | %s |\n", s.name.c_str(), s.unit.c_str(),
                      format_spread(v.reference).c_str(), format_spread(v.box2d).c_str(), v.difference, v.tolerance,
                      verdict == "FAIL" ? "**FAIL**" : verdict.c_str());
        rows += row;
    }
    result.report = {{"scenario", ref_s.name},
                     {"mode", "ensemble"},
                     {"pass", result.pass},
                     {"reference_members", n},
                     {"box2d_members", m},
                     {"start_perturbation_m", kStartPerturbation_m},
                     {"statistics_judged", judged},
                     {"false_fail_rate", kFalseFailRate},
                     {"spreads", k},
                     {"parting_threshold_m", parting_threshold_m},
                     {"horizon_s", parted ? nlohmann::json(horizon_s) : nlohmann::json(nullptr)},
                     {"statistics", list}};

    std::string md = "# soilbin compare --seeds " + std::to_string(n) + ": " + ref_s.name + "\n\n";
    md += std::string("Verdict: **") + (result.pass ? "PASS" : "FAIL") + "**. One bed (" +
          std::to_string(initial.size()) + " discs), run for " + std::to_string(ref_s.run.duration_s) +
          " s on the reference kernel from " + std::to_string(n) +
          " perturbed starts (each disc moved by up to 6e-8 m) and on the hybrid from " +
          (m == 1 ? std::string("the bed itself") : std::to_string(m) + " perturbed starts") + ".\n\n";
    char line[512];
    if (parted)
        std::snprintf(line, sizeof line,
                      "The reference members part (RMS distance between two of them above %.2g m, a tenth of the "
                      "mean radius) at t = %.4g s: past it, trajectories are information, not a verdict.\n\n",
                      parting_threshold_m, horizon_s);
    else
        std::snprintf(line, sizeof line,
                      "The reference members stay within %.2g m of each other (a tenth of the mean radius) over the "
                      "whole run: trajectories are judged too.\n\n",
                      parting_threshold_m);
    md += line;
    md +=
        "| statistic | unit | reference mean +/- sd | box2d | difference | tolerance | verdict |\n"
        "|---|---|---|---|---|---|---|\n" +
        rows;
    std::snprintf(line, sizeof line,
                  "\nRule: |box2d - reference mean| <= k sd sqrt(1/N + 1/M) + floor (one-sided for the map overlap "
                  "and the trajectories), k = %.3g: Student's t on %zu degrees of freedom at 1 - %.2g / (2 x %zu), "
                  "so that a faithful engine fails one of the %zu judged statistics in %.0f %% of comparisons; "
                  "pairwise statistics compare the members with each other and the hybrid with each member "
                  "(docs/box2d-engine.md).\n",
                  k, n - 1, kFalseFailRate, judged, judged, 100.0 * kFalseFailRate);
    md += line;
    md += "Each run's own results: the `reference-*/` and `box2d*/` folders beside this file.\n";
    if (options.pictures) {
        pictures::render_results(ref_dirs.front(), {});
        pictures::render_results(options.out_dir / (m == 1 ? "box2d" : "box2d-1"), {});
        md += std::string("\n## The bonds at the end\n\n| reference member 1 | box2d |\n|---|---|\n") +
              "| ![reference](reference-1/pictures/final.png) | ![box2d](" + (m == 1 ? "box2d" : "box2d-1") +
              "/pictures/final.png) |\n";
    }
    write_file_atomically(options.out_dir / "compare.json", result.report.dump(2) + "\n");
    write_file_atomically(options.out_dir / "compare.md", md);
    return result;
}

}  // namespace soilbin
