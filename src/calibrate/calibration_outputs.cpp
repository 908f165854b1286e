#include "calibrate/calibration_outputs.hpp"

#include <cmath>
#include <cstdio>

#include "observers/atomic_file.hpp"
#include "observers/csv_text.hpp"
#include "pictures/colours.hpp"
#include "pictures/image_file.hpp"
#include "pictures/plot.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/toml_reader.hpp"

namespace soilbin::calibrate {

namespace fs = std::filesystem;

namespace {

std::string calibration_csv(const CalibrationPlan& plan, const CalibrationResult& result) {
    CsvText csv;
    csv.field(std::string("evaluation"));
    for (const Parameter& q : plan.parameters) csv.field(q.key);
    for (const Target& t : plan.targets) {
        csv.field(t.label() + " mean");
        csv.field(t.label() + " sd");
    }
    csv.field(std::string("objective")).end_row();
    for (std::size_t k = 0; k < result.evaluations.size(); ++k) {
        const Evaluation& e = result.evaluations[k];
        csv.field(static_cast<unsigned long long>(k));
        for (const double v : e.parameters) csv.field(v);
        for (const TargetValue& t : e.targets) {
            csv.field(t.mean);
            if (std::isnan(t.sd))
                csv.field(std::string());
            else
                csv.field(t.sd);
        }
        csv.field(e.objective).end_row();
    }
    return csv.str();
}

std::string text(const char* format, double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

std::string report_md(const CalibrationPlan& plan, const CalibrationResult& result) {
    const Evaluation& best = result.evaluations[result.best];
    std::string md = "# Calibration " + plan.name + "\n\n";
    md += "From `" + plan.file.string() + "`: " + std::to_string(result.evaluations.size()) + " evaluations of " +
          std::to_string(plan.seeds) + " seed(s) each (run.seed = 1.." + std::to_string(plan.seeds) + "), NLopt " +
          optimizer_name(plan.optimizer) + ". ";
    md += result.stop_reason.empty() ? std::string("Still running.") : "Stopped: " + result.stop_reason + ".";
    if (result.wall_time_s > 0.0)
        md += " This invocation took " + text("%.0f", result.wall_time_s) + " s (a resumed one only what it ran).";
    md += "\n\nThe best is evaluation " + std::to_string(result.best) + " (objective " + text("%.4g", best.objective) +
          ").\n\n## Targets\n\n";
    md += "| target | wanted | tolerance | start (mean +/- sd) | best (mean +/- sd) | n | within |\n";
    md += "|---|---|---|---|---|---|---|\n";
    const Evaluation& first = result.evaluations.front();
    const auto with_sd = [](const TargetValue& v) {
        return text("%.4g", v.mean) + (std::isnan(v.sd) ? std::string(" (one seed)") : " +/- " + text("%.2g", v.sd));
    };
    for (std::size_t t = 0; t < plan.targets.size(); ++t) {
        const Target& target = plan.targets[t];
        const bool within = std::fabs(best.targets[t].mean - target.value) <= target.tolerance;
        md += "| `" + target.label() + "` | " + text("%.4g", target.value) + " | " + text("%.3g", target.tolerance) +
              " | " + with_sd(first.targets[t]) + " | " + with_sd(best.targets[t]) + " | " +
              std::to_string(best.targets[t].n) + " | " + (within ? "yes" : "no") + " |\n";
    }
    md += "\n## Parameters\n\n| key | bounds | scale | start | best |\n|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < plan.parameters.size(); ++k) {
        const Parameter& q = plan.parameters[k];
        md += "| `" + q.key + "` | [" + number_text(q.lower) + ", " + number_text(q.upper) + "] | " +
              (q.log_scale ? "log" : "linear") + " | " + number_text(q.start) + " | " +
              text("%.5g", best.parameters[k]) + " |\n";
    }
    md +=
        "\nEvery evaluation: `calibration.csv`; the search: `plots/convergence.png`; the fitted scenario: "
        "`best.toml`.\n";
    return md;
}

pictures::PlotSpec convergence_plot(const CalibrationResult& result) {
    pictures::PlotSpec plot;
    plot.title = "Calibration: the objective at each evaluation";
    plot.x_label = "evaluation";
    plot.y_label = "log10 objective, sum of ((mean - wanted) / tolerance)^2";
    pictures::Series each, best;
    each.name = "each evaluation";
    each.colour = pictures::series_colour(0);
    best.name = "best so far";
    best.colour = pictures::series_colour(1);
    best.dashed = true;
    double lowest = INFINITY;
    for (std::size_t k = 0; k < result.evaluations.size(); ++k) {
        const double f = std::log10(std::max(result.evaluations[k].objective, 1e-12));
        lowest = std::min(lowest, f);
        each.x.push_back(static_cast<double>(k));
        each.y.push_back(f);
        best.x.push_back(static_cast<double>(k));
        best.y.push_back(lowest);
    }
    plot.series = {each, best};
    return plot;
}

}  // namespace

void write_calibration_outputs(const CalibrationPlan& plan, const fs::path& out, const CalibrationResult& result) {
    if (result.evaluations.empty()) return;
    write_file_atomically(out / "calibration.csv", calibration_csv(plan, result));
    const Evaluation& best = result.evaluations[result.best];
    write_file_atomically(out / "best.toml", resolved_scenario_text(plan.best_scenario.string(),
                                                                    parameter_overrides(plan, best.parameters)));
    write_file_atomically(out / "report.md", report_md(plan, result));
    fs::create_directories(out / "plots");
    const pictures::PlotSpec plot = convergence_plot(result);
    pictures::write_image(out / "plots" / "convergence", pictures::ImageFormat::png, 1400, 800, [&](cairo_t* cr) {
        pictures::draw_plot(cr, {0, 0, 1400, 800}, plot);
    });
}

}  // namespace soilbin::calibrate
