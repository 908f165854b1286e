#include "compare/compare_engines.hpp"

#include <cstdio>

#include <omp.h>

#include "compare/metrics.hpp"
#include "observers/atomic_file.hpp"
#include "pictures/render_results.hpp"
#include "simulation/prepare_packing.hpp"
#include "simulation/run_simulation.hpp"

namespace soilbin {

namespace {

std::string markdown_report(const Scenario& s, const std::vector<Metric>& metrics, bool pass, const nlohmann::json& ref,
                            const nlohmann::json& b2d, bool pictures) {
    std::string md = "# soilbin compare: " + s.name + "\n\n";
    md += std::string("Verdict: **") + (pass ? "PASS" : "FAIL") + "**. Both engines ran the same bed (" +
          std::to_string(ref["elements"].get<long>()) + " discs, " + std::to_string(ref["bonds_initial"].get<long>()) +
          " bonds) for " + std::to_string(s.run.duration_s) + " s.\n\n";
    md += "| metric | unit | reference | box2d | difference | tolerance | verdict |\n|---|---|---|---|---|---|---|\n";
    char row[512];
    for (const Metric& m : metrics) {
        std::snprintf(row, sizeof row, "| %s | %s | %.6g | %.6g | %.3g | %.3g | %s |\n", m.name.c_str(), m.unit.c_str(),
                      m.reference, m.box2d, m.difference, m.tolerance, m.pass ? "pass" : "**FAIL**");
        md += row;
    }
    md += "\nRules:\n\n";
    for (const Metric& m : metrics) md += "- `" + m.name + "`: " + m.rule + "\n";
    std::snprintf(row, sizeof row,
                  "\nWall time: reference %.2f s (%.3g particle-steps/s), box2d %.2f s (%.3g particle-steps/s).\n",
                  ref["wall_time_s"].get<double>(), ref["particle_steps_per_second"].get<double>(),
                  b2d["wall_time_s"].get<double>(), b2d["particle_steps_per_second"].get<double>());
    md += row;
    md += "Each engine's own results: `reference/` and `box2d/` beside this file.\n";
    if (pictures)
        md +=
            "\n## The bonds at the end\n\n| reference | box2d |\n|---|---|\n"
            "| ![reference](reference/pictures/final.png) | ![box2d](box2d/pictures/final.png) |\n";
    return md;
}

}  // namespace

std::unique_ptr<Engine> box2d_engine_for(const Scenario& b2d_s, World bed, const EngineFactory& box2d_factory) {
    bed.tools = tools_at_start(b2d_s);
    return box2d_factory ? box2d_factory(b2d_s, std::move(bed)) : make_engine("box2d", b2d_s, std::move(bed));
}

CompareResult compare_engines(const Scenario& ref_s, const Scenario& b2d_s, const CompareOptions& options,
                              const EngineFactory& box2d_factory) {
    omp_set_num_threads(options.threads);
    Progress progress(options.show_progress);
    RunOptions run_options;
    double settle_wall_time_s = 0.0;
    PreparedPacking prepared = prepared_bed(ref_s, run_options, progress, settle_wall_time_s);
    const Discs initial = prepared.world.discs;

    run_options.threads = options.threads;
    run_options.show_progress = options.show_progress;
    run_options.out_dir = options.out_dir / "box2d";
    run_options.resolved_scenario_toml = options.box2d_scenario_toml;
    const EngineRun b2d = run_prepared(b2d_s, box2d_engine_for(b2d_s, prepared.world, box2d_factory), prepared.report,
                                       settle_wall_time_s, run_options, progress);
    run_options.out_dir = options.out_dir / "reference";
    run_options.resolved_scenario_toml = options.reference_scenario_toml;
    const EngineRun ref = run_prepared(ref_s, make_engine("reference", ref_s, std::move(prepared.world)),
                                       prepared.report, settle_wall_time_s, run_options, progress);

    const std::vector<Metric> metrics = compare_runs(ref_s, ref, b2d, initial);
    CompareResult result;
    result.pass = std::all_of(metrics.begin(), metrics.end(), [](const Metric& m) { return m.pass; });
    nlohmann::json list = nlohmann::json::array();
    for (const Metric& m : metrics) list.push_back(metric_json(m));
    result.report = {{"scenario", ref_s.name},
                     {"pass", result.pass},
                     {"metrics", list},
                     {"reference", ref.summary},
                     {"box2d", b2d.summary}};
    if (options.pictures)
        for (const char* engine : {"reference", "box2d"}) pictures::render_results(options.out_dir / engine, {});
    write_file_atomically(options.out_dir / "compare.json", result.report.dump(2) + "\n");
    write_file_atomically(options.out_dir / "compare.md",
                          markdown_report(ref_s, metrics, result.pass, ref.summary, b2d.summary, options.pictures));
    return result;
}

}  // namespace soilbin
