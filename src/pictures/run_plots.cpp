#include "pictures/run_plots.hpp"

#include <algorithm>
#include <tuple>

#include "pictures/bond_rose.hpp"

namespace soilbin::pictures {

namespace {

constexpr int kPlotWidth_px = 1400, kPlotHeight_px = 800;
const char* const kTimeLabel = "time t (s)";

Series column_series(const Timeseries& t, const std::string& column, std::string name, Rgb colour, double scale = 1.0) {
    Series s;
    s.name = std::move(name);
    s.x = t.column("time_s");
    s.y = t.column(column);
    for (double& v : s.y) v *= scale;
    s.colour = colour;
    return s;
}

}  // namespace

PlotSpec bonds_broken_plot(const Timeseries& t) {
    using bonds::FailureMode;
    PlotSpec plot;
    plot.title = "Bonds broken, by failure mode";
    plot.x_label = kTimeLabel;
    plot.y_label = "bonds broken";
    plot.y_includes_zero = true;
    plot.legend = LegendPlace::top_left;  // the counts only grow
    Series total;
    total.name = "all modes";
    total.x = t.column("time_s");
    total.y.assign(total.x.size(), 0.0);
    total.colour = kInk;
    total.dashed = true;
    for (const auto& [mode, column, name] :
         {std::tuple{FailureMode::tensile, "broken_tensile", "tensile"},
          std::tuple{FailureMode::shear_compression, "broken_shear_compression", "shear, compression"},
          std::tuple{FailureMode::shear_tension, "broken_shear_tension", "shear, tension"}}) {
        plot.series.push_back(column_series(t, column, name, mode_colour(mode)));
        for (std::size_t k = 0; k < total.y.size(); ++k) total.y[k] += plot.series.back().y[k];
    }
    plot.series.push_back(std::move(total));
    return plot;
}

PlotSpec tool_force_plot(const Timeseries& t, const Scenario& scenario, bool vertical) {
    PlotSpec plot;
    plot.title = vertical ? "Vertical force of the soil on each tool" : "Horizontal force of the soil on each tool";
    plot.x_label = kTimeLabel;
    plot.y_label = vertical ? "vertical force F_y (N)" : "horizontal force F_x (N)";
    plot.y_includes_zero = true;
    for (std::size_t k = 0; k < scenario.tools.size(); ++k) {
        const std::string& name = scenario.tools[k].name;
        plot.series.push_back(column_series(t, name + (vertical ? "_fy_N" : "_fx_N"), name, series_colour(k)));
        plot.series.back().width_px = 1.5;
    }
    return plot;
}

PlotSpec prescribed_disc_plot(const Timeseries& t, bool torque) {
    PlotSpec plot;
    plot.title = torque ? "Torque on each prescribed disc" : "Force on each prescribed disc";
    plot.x_label = kTimeLabel;
    plot.y_label = torque ? "torque (N m)" : "force (N)";
    plot.y_includes_zero = true;
    std::size_t colour = 0;
    for (const std::string& name : t.names) {
        const std::string suffix = "_fx_N";
        if (!name.starts_with("disc") || !name.ends_with(suffix)) continue;
        const std::string disc = name.substr(0, name.size() - suffix.size());
        if (torque) {
            plot.series.push_back(column_series(t, disc + "_torque_Nm", disc, series_colour(colour++)));
        } else {
            plot.series.push_back(column_series(t, disc + "_fx_N", disc + " F_x", series_colour(colour++)));
            plot.series.push_back(column_series(t, disc + "_fy_N", disc + " F_y", series_colour(colour++)));
        }
    }
    return plot;
}

PlotSpec kinetic_energy_plot(const Timeseries& t) {
    PlotSpec plot;
    plot.title = "Kinetic energy of the discs";
    plot.x_label = kTimeLabel;
    plot.y_label = "kinetic energy (J)";
    plot.y_includes_zero = true;
    plot.series.push_back(column_series(t, "kinetic_energy_J", "", series_colour(0)));
    return plot;
}

PlotSpec surface_profile_plot(const SurfaceProfile& initial, const SurfaceProfile& final_profile) {
    PlotSpec plot;
    plot.title = "Soil surface: highest disc top in 1 cm bins";
    plot.x_label = "x (m)";
    plot.y_label = "surface height (mm)";
    plot.legend = LegendPlace::bottom_centre;  // between the tools, below the heaved surface
    for (const auto& [profile, name, colour, dashed] :
         {std::tuple{&initial, "at bonding (t = 0)", kWall, true},
          std::tuple{&final_profile, "at the end", series_colour(1), false}}) {
        Series s;
        s.name = name;
        s.x = profile->x_m;
        for (const double top : profile->top_m) s.y.push_back(top * 1e3);
        s.colour = colour;
        s.dashed = dashed;
        s.width_px = 2.5;
        plot.series.push_back(std::move(s));
    }
    if (!initial.x_m.empty()) {
        const double half_bin_m = 0.5 * (initial.x_m.size() > 1 ? initial.x_m[1] - initial.x_m[0] : 0.0);
        plot.x_range = std::pair{initial.x_m.front() - half_bin_m, initial.x_m.back() + half_bin_m};
    }
    return plot;
}

std::vector<std::filesystem::path> write_run_plots(const std::filesystem::path& folder, ImageFormat format,
                                                   const Scenario& scenario, const Timeseries& timeseries,
                                                   const DiscPositions& initial, const DiscPositions& final_discs,
                                                   const std::vector<SavedBond>& bonds) {
    std::vector<std::filesystem::path> written;
    const Rect whole{0, 0, kPlotWidth_px, kPlotHeight_px};
    auto one = [&](const char* stem, const PlotSpec& plot) {
        written.push_back(write_image(folder / stem, format, kPlotWidth_px, kPlotHeight_px,
                                      [&](cairo_t* cr) { draw_plot(cr, whole, plot); }));
    };
    one("bonds_broken", bonds_broken_plot(timeseries));
    if (!scenario.tools.empty()) {
        // Two panels, one above the other, on one time axis.
        const PlotSpec vertical = tool_force_plot(timeseries, scenario, true);
        const PlotSpec horizontal = tool_force_plot(timeseries, scenario, false);
        written.push_back(
            write_image(folder / "tool_forces", format, kPlotWidth_px, 2 * kPlotHeight_px, [&](cairo_t* cr) {
                draw_plot(cr, whole, vertical);
                draw_plot(cr, {0, kPlotHeight_px, kPlotWidth_px, kPlotHeight_px}, horizontal);
            }));
    }
    if (const PlotSpec force = prescribed_disc_plot(timeseries, false); !force.series.empty()) {
        const PlotSpec torque = prescribed_disc_plot(timeseries, true);
        written.push_back(
            write_image(folder / "prescribed_discs", format, kPlotWidth_px, 2 * kPlotHeight_px, [&](cairo_t* cr) {
                draw_plot(cr, whole, force);
                draw_plot(cr, {0, kPlotHeight_px, kPlotWidth_px, kPlotHeight_px}, torque);
            }));
    }
    one("kinetic_energy", kinetic_energy_plot(timeseries));
    one("surface_profile", surface_profile_plot(surface_profile(initial, scenario.bin.width_m),
                                                surface_profile(final_discs, scenario.bin.width_m)));
    written.push_back(write_bond_rose(folder, format, initial, bonds));
    return written;
}

}  // namespace soilbin::pictures
