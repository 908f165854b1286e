#include "sweep/sweep_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

#include "pictures/montage.hpp"
#include "pictures/plot.hpp"

namespace soilbin::sweep {

namespace fs = std::filesystem;

const std::vector<std::string> kHeadlineMetrics = {
    "bonds_broken.tensile",
    "bonds_broken.shear_compression",
    "bonds_broken.shear_tension",
    "first_failure_time_s",
    "metrics.failure_zones.*.area_m2",
    "metrics.failure_plane_angle_deg.*.enclosing_deg",
    "metrics.surface_heave_m.*.max_m",
    "tools.*.work_on_soil_J",
    "tools.*.peak_force_N",
};

namespace {

constexpr int kWidth_px = 900, kHeight_px = 600;
constexpr std::size_t kMontagePanels = 26;

// The part of `column` that '*' in `pattern` stands for; nullopt where it does not match.
std::optional<std::string> match(const std::string& pattern, const std::string& column) {
    const auto star = pattern.find('*');
    if (star == std::string::npos) return column == pattern ? std::optional<std::string>("") : std::nullopt;
    const std::string head = pattern.substr(0, star), tail = pattern.substr(star + 1);
    if (column.size() <= head.size() + tail.size() || column.compare(0, head.size(), head) != 0 ||
        column.compare(column.size() - tail.size(), tail.size(), tail) != 0)
        return std::nullopt;
    std::string middle = column.substr(head.size(), column.size() - head.size() - tail.size());
    if (middle.find('.') != std::string::npos) return std::nullopt;
    return middle;
}

std::optional<double> as_number(const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::string file_name(const std::string& text) {
    std::string out;
    for (const char c : text) {
        if (c == '*') continue;
        const bool kept = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_';
        out += kept ? c : '_';
    }
    std::string collapsed;  // "failure_zones..area_m2" -> "failure_zones.area_m2"
    for (const char c : out)
        if (!(c == '.' && !collapsed.empty() && collapsed.back() == '.')) collapsed += c;
    return collapsed;
}

double number_or_nan(const nlohmann::json& v) { return v.is_number() ? v.get<double>() : NAN; }

// Where each value of an axis sits on the x axis: the number itself, or its
// place in the list where the values are not all numbers.
std::vector<double> x_positions(const Axis& axis, bool& numeric) {
    std::vector<double> x;
    numeric = true;
    for (const std::string& v : axis.values) {
        const auto n = as_number(v);
        numeric = numeric && n.has_value();
        x.push_back(n.value_or(0.0));
    }
    if (!numeric)
        for (std::size_t k = 0; k < x.size(); ++k) x[k] = static_cast<double>(k);
    return x;
}

}  // namespace

std::vector<fs::path> write_sweep_plots(const Plan& plan, const nlohmann::json& tables, const fs::path& out_dir) {
    std::vector<fs::path> written;
    const nlohmann::json& grid = tables.at("grid_points");
    if (grid.empty()) return written;
    std::vector<std::string> columns;
    for (const auto& g : grid)
        for (auto it = g.at("stats").begin(); it != g.at("stats").end(); ++it)
            if (std::find(columns.begin(), columns.end(), it.key()) == columns.end()) columns.push_back(it.key());
    const std::size_t seeds = plan.axes.back().values.size();
    const std::size_t varied = plan.axes.size() - 1;  // the seed axis is not plotted against
    for (std::size_t a = 0; a < varied; ++a) {
        const Axis& axis = plan.axes[a];
        if (axis.values.size() < 2) continue;
        bool numeric = true;
        const std::vector<double> x = x_positions(axis, numeric);
        std::string x_label = axis.key;
        if (!numeric) {
            x_label += " (";
            for (std::size_t k = 0; k < axis.values.size(); ++k)
                x_label += (k ? ", " : "") + std::to_string(k) + ": " + axis.values[k];
            x_label += ")";
        }
        for (const std::string& pattern : kHeadlineMetrics) {
            pictures::PlotSpec plot;
            plot.title = "mean and sd over " + std::to_string(seeds) + " seed" + (seeds == 1 ? "" : "s");
            const auto [x_lo, x_hi] = std::minmax_element(x.begin(), x.end());
            const double span = *x_hi - *x_lo, cap = 0.01 * span;
            plot.x_range = std::pair(*x_lo - 0.05 * span, *x_hi + 0.05 * span);  // room for the end bars
            plot.x_label = x_label;
            plot.y_label = pattern;
            for (const std::string& column : columns) {
                const auto tool = match(pattern, column);
                if (!tool) continue;
                // A line per value of the other varied keys (and per tool).
                std::map<std::string, std::vector<std::size_t>> members;
                for (std::size_t g = 0; g < grid.size(); ++g) {
                    const Point& first = plan.points[g * seeds];
                    std::string label = *tool;
                    for (std::size_t b = 0; b < varied; ++b)
                        if (b != a && plan.axes[b].values.size() > 1)
                            label +=
                                (label.empty() ? "" : ", ") + first.settings[b].first + "=" + first.settings[b].second;
                    members[label].push_back(g);
                }
                for (const auto& [label, gs] : members) {
                    pictures::Series mean, spread;
                    mean.name = label;
                    mean.colour = spread.colour = pictures::series_colour(plot.series.size() / 2);
                    spread.width_px = 1.5;
                    for (const std::size_t g : gs) {
                        const Point& first = plan.points[g * seeds];
                        const auto value = std::find(axis.values.begin(), axis.values.end(), first.settings[a].second);
                        const double xv = x[static_cast<std::size_t>(value - axis.values.begin())];
                        const auto stats = grid[g].at("stats").find(column);
                        if (stats == grid[g].at("stats").end()) continue;
                        const double m = number_or_nan(stats->at("mean")), sd = number_or_nan(stats->at("sd"));
                        if (std::isnan(m)) continue;
                        mean.x.push_back(xv);
                        mean.y.push_back(m);
                        if (!std::isnan(sd)) {  // a bar of one sd each side with its caps, then a break
                            spread.x.insert(spread.x.end(),
                                            {xv, xv, NAN, xv - cap, xv + cap, NAN, xv - cap, xv + cap, NAN});
                            spread.y.insert(spread.y.end(),
                                            {m - sd, m + sd, NAN, m - sd, m - sd, NAN, m + sd, m + sd, NAN});
                        }
                    }
                    if (mean.x.empty()) continue;
                    plot.series.push_back(std::move(mean));
                    plot.series.push_back(std::move(spread));
                }
            }
            if (plot.series.empty()) continue;
            const fs::path stem = out_dir / "plots" / (file_name(pattern) + "_vs_" + file_name(axis.key));
            fs::create_directories(stem.parent_path());
            written.push_back(
                pictures::write_image(stem, pictures::ImageFormat::png, kWidth_px, kHeight_px, [&](cairo_t* cr) {
                    pictures::draw_plot(cr, {0, 0, kWidth_px, kHeight_px}, plot);
                }));
        }
    }
    return written;
}

fs::path write_sweep_montage(const Plan& plan, const fs::path& out_dir) {
    const std::size_t seeds = plan.axes.back().values.size();
    std::vector<pictures::MontagePanel> panels;
    for (std::size_t g = 0; g < plan.grid_points; ++g) {
        const Point& first = plan.points[g * seeds];
        const fs::path dir = out_dir / "points" / first.id;
        if (!fs::exists(dir / "summary.json")) continue;
        std::string label;
        for (std::size_t a = 0; a + 1 < plan.axes.size(); ++a)
            label += (label.empty() ? "" : ", ") + first.settings[a].first + " = " + first.settings[a].second;
        label += (label.empty() ? "" : ", ") + std::string("seed ") + first.settings.back().second;
        panels.push_back({dir, label});
    }
    // A panel a grid point, lettered (a) to (z): a bigger grid is seen in its plots.
    if (panels.empty() || panels.size() > kMontagePanels) return {};
    return pictures::write_montage(out_dir / "montage", pictures::ImageFormat::png, panels, pictures::RenderOptions{});
}

}  // namespace soilbin::sweep
