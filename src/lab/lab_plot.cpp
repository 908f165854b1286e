#include "lab/lab_plot.hpp"

#include <cmath>

#include "pictures/colours.hpp"
#include "pictures/image_file.hpp"
#include "pictures/plot.hpp"
#include "scenario/toml_reader.hpp"

namespace soilbin::lab {

namespace {

using pictures::PlotSpec;
using pictures::Series;

constexpr int kWidth_px = 1400, kHeight_px = 800;

Series scaled(const LabCurve& c, const std::string& x, double x_scale, const std::string& y, double y_scale,
              std::string name, std::size_t colour, const std::vector<std::size_t>& rows) {
    Series s;
    s.name = std::move(name);
    s.colour = pictures::series_colour(colour);
    const std::vector<double> xs = c.column(x), ys = c.column(y);
    for (const std::size_t k : rows) {
        s.x.push_back(x_scale * xs[k]);
        s.y.push_back(y_scale * ys[k]);
    }
    return s;
}

std::vector<std::size_t> all_rows(const LabCurve& c) {
    std::vector<std::size_t> rows(c.rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) rows[k] = k;
    return rows;
}

PlotSpec lab_plot(LabKind kind, const LabCurve& c) {
    PlotSpec plot;
    plot.y_includes_zero = true;
    if (kind == LabKind::bending) {
        plot.title = "Three-point bending: the loader's load against its travel";
        plot.x_label = "deflection (mm)";
        plot.y_label = "load F (N)";
        plot.series.push_back(scaled(c, "deflection_m", 1e3, "load_N", 1.0, "", 0, all_rows(c)));
    } else if (kind == LabKind::tension) {
        plot.title = "Direct pull: stress against strain";
        plot.x_label = "axial strain (%)";
        plot.y_label = "tensile stress (kPa)";
        plot.series.push_back(scaled(c, "strain", 100.0, "stress_Pa", 1e-3, "", 0, all_rows(c)));
    } else {
        plot.title = "Biaxial compression: deviator stress against axial strain";
        plot.x_label = "axial strain (%)";
        plot.y_label = "deviator stress sigma_1 - sigma_3 (kPa)";
        plot.legend = pictures::LegendPlace::bottom_right;
        const std::vector<double> confining = c.column("confining_Pa");
        const std::size_t n = confining.size();
        for (std::size_t start = 0, k = 1; k <= n; ++k) {
            if (k < n && confining[k] == confining[start]) continue;
            std::vector<std::size_t> rows;
            for (std::size_t j = start; j < k; ++j) rows.push_back(j);
            plot.series.push_back(scaled(c, "axial_strain", 100.0, "deviator_Pa", 1e-3,
                                         "sigma_3 = " + number_text(1e-3 * confining[start]) + " kPa",
                                         plot.series.size(), rows));
            start = k;
        }
    }
    return plot;
}

}  // namespace

std::filesystem::path write_lab_plot(const std::filesystem::path& plots_dir, LabKind kind, const LabCurve& curve) {
    std::filesystem::create_directories(plots_dir);
    const PlotSpec plot = lab_plot(kind, curve);
    return pictures::write_image(plots_dir / "lab_curve", pictures::ImageFormat::png, kWidth_px, kHeight_px,
                                 [&](cairo_t* cr) {
                                     pictures::draw_plot(cr, {0, 0, kWidth_px, kHeight_px}, plot);
                                 });
}

}  // namespace soilbin::lab
