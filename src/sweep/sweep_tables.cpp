#include "sweep/sweep_tables.hpp"

#include <cmath>
#include <map>
#include <utility>

#include "observers/csv_text.hpp"
#include "sweep/sweep_stats.hpp"

namespace soilbin::sweep {

namespace {

// A column's names in the order they were first met, over every run.
struct Columns {
    std::vector<std::string> names;
    std::map<std::string, std::size_t> where;
    void add(const std::string& name) {
        if (where.emplace(name, names.size()).second) names.push_back(name);
    }
};

// A number, or an empty field where there is none (NaN: a missing value, an sd of one run).
void number_field(CsvText& csv, double value) {
    if (std::isnan(value))
        csv.field(std::string());
    else
        csv.field(value);
}

nlohmann::json number_json(double value) { return std::isnan(value) ? nlohmann::json(nullptr) : nlohmann::json(value); }

// What measures the machine, not the soil: left out, so that the same sweep
// always writes the same tables (resumed or not, on any number of jobs).
bool machine_column(const std::string& name) {
    const auto ends_with = [&](const std::string& tail) {
        return name.size() >= tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
    };
    return ends_with("wall_time_s") || name == "particle_steps_per_second" || name == "threads";
}

constexpr const char* kStatNames[] = {"n", "mean", "sd", "min", "max", "ci95_low", "ci95_high"};

std::vector<double> stat_values(const ColumnStats& s) {
    return {static_cast<double>(s.n), s.mean, s.sd, s.min, s.max, s.ci95_low, s.ci95_high};
}

}  // namespace

SweepTables sweep_tables(const Plan& plan, const std::vector<std::optional<nlohmann::json>>& summaries,
                         const std::string& command_line) {
    SweepTables out;
    // Each run's scalars, by column.
    Columns columns;
    std::vector<std::vector<double>> run_values(plan.points.size());
    for (std::size_t k = 0; k < plan.points.size(); ++k) {
        if (!summaries[k]) continue;
        ++out.points_done;
        for (const auto& [name, value] : summary_scalars(*summaries[k]))
            if (!machine_column(name)) columns.add(name);
    }
    for (std::size_t k = 0; k < plan.points.size(); ++k) {
        if (!summaries[k]) continue;
        run_values[k].assign(columns.names.size(), NAN);
        for (const auto& [name, value] : summary_scalars(*summaries[k]))
            if (auto it = columns.where.find(name); it != columns.where.end()) run_values[k][it->second] = value;
    }

    CsvText runs;
    runs.field(std::string("point")).field(std::string("grid_point"));
    for (const Axis& a : plan.axes) runs.field(a.key);
    for (const std::string& name : columns.names) runs.field(name);
    runs.end_row();
    nlohmann::json points_json = nlohmann::json::array();
    for (const Point& p : plan.points) {
        nlohmann::json settings = nlohmann::json::object();
        for (const auto& [key, value] : p.settings) settings[key] = value;
        nlohmann::json entry = {{"id", p.id}, {"grid_point", p.grid_point}, {"settings", settings}};
        if (summaries[p.index]) {
            runs.field(p.id).field(static_cast<unsigned long long>(p.grid_point));
            for (const auto& setting : p.settings) runs.quoted_field(setting.second);
            nlohmann::json scalars = nlohmann::json::object();
            for (std::size_t c = 0; c < columns.names.size(); ++c) {
                number_field(runs, run_values[p.index][c]);
                scalars[columns.names[c]] = number_json(run_values[p.index][c]);
            }
            runs.end_row();
            entry["scalars"] = std::move(scalars);
        }
        points_json.push_back(std::move(entry));
    }
    out.runs_csv = runs.str();

    // A grid point's runs are its seeds: the points index / seeds.
    CsvText summary;
    summary.field(std::string("grid_point"));
    for (std::size_t a = 0; a + 1 < plan.axes.size(); ++a) summary.field(plan.axes[a].key);
    summary.field(std::string("runs"));
    for (const std::string& name : columns.names)
        for (const char* stat : kStatNames) summary.field(name + "." + stat);
    summary.end_row();
    nlohmann::json grid_json = nlohmann::json::array();
    const std::size_t seeds = plan.axes.back().values.size();
    for (std::size_t g = 0; g < plan.grid_points; ++g) {
        const Point& first = plan.points[g * seeds];
        std::vector<std::size_t> done;
        for (std::size_t s = 0; s < seeds; ++s)
            if (summaries[g * seeds + s]) done.push_back(g * seeds + s);
        nlohmann::json settings = nlohmann::json::object();
        summary.field(static_cast<unsigned long long>(g));
        for (std::size_t a = 0; a + 1 < plan.axes.size(); ++a) {
            summary.quoted_field(first.settings[a].second);
            settings[first.settings[a].first] = first.settings[a].second;
        }
        summary.field(static_cast<unsigned long long>(done.size()));
        nlohmann::json stats_json = nlohmann::json::object();
        for (std::size_t c = 0; c < columns.names.size(); ++c) {
            std::vector<double> values;
            for (const std::size_t k : done)
                if (!std::isnan(run_values[k][c])) values.push_back(run_values[k][c]);
            const std::vector<double> stats = stat_values(column_stats(values));
            nlohmann::json one = nlohmann::json::object();
            for (std::size_t s = 0; s < stats.size(); ++s) {
                number_field(summary, stats[s]);
                one[kStatNames[s]] = number_json(stats[s]);
            }
            stats_json[columns.names[c]] = std::move(one);
        }
        summary.end_row();
        grid_json.push_back({{"grid_point", g}, {"settings", settings}, {"runs", done.size()}, {"stats", stats_json}});
    }
    out.summary_csv = summary.str();

    out.json = plan.identity();
    out.json["command"] = command_line;
    out.json["seeds"] = seeds;
    out.json["points_planned"] = plan.points.size();
    out.json["points_done"] = out.points_done;
    out.json["points"] = std::move(points_json);
    out.json["grid_points"] = std::move(grid_json);
    return out;
}

}  // namespace soilbin::sweep
