#include "pictures/render_results.hpp"

#include <algorithm>
#include <cmath>

#include "pictures/image_file.hpp"
#include "pictures/run_plots.hpp"
#include "pictures/saved_run.hpp"

namespace soilbin::pictures {

namespace fs = std::filesystem;

namespace {

constexpr double kStripScale = 0.5;  // each strip panel at half size
constexpr int kStripGap_px = 12;

std::vector<ImageFormat> formats(const RenderOptions& o) {
    std::vector<ImageFormat> f{ImageFormat::png};
    if (o.svg) f.push_back(ImageFormat::svg);
    if (o.pdf) f.push_back(ImageFormat::pdf);
    return f;
}

}  // namespace

PictureOptions picture_options(const RenderOptions& options, const SavedRun& run) {
    PictureOptions picture;
    picture.colour_modes = options.colour_modes;
    picture.colour_displacement = options.colour_displacement;
    picture.displacement_full_scale_m = displacement_full_scale_m(run.initial, run.final_state().discs);
    return picture;
}

double displacement_full_scale_m(const DiscPositions& initial, const DiscPositions& final_discs) {
    std::vector<double> d;
    for (std::size_t k = 0; k < std::min(initial.size(), final_discs.size()); ++k)
        d.push_back(length(final_discs.centre_m[k] - initial.centre_m[k]));
    if (d.empty()) return 1e-3;
    const auto at = d.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(d.size() - 1));
    std::nth_element(d.begin(), at, d.end());
    const double v = std::max(*at, 1e-4);
    const double power = std::pow(10.0, std::floor(std::log10(v)));
    for (const double m : {1.0, 2.0, 5.0})
        if (m * power >= v) return m * power;
    return 10.0 * power;
}

std::vector<fs::path> render_results(const fs::path& dir, const RenderOptions& options) {
    const SavedRun run = read_saved_run(dir);
    const PictureOptions picture = picture_options(options, run);
    const PixelMap& map = run.map;
    auto draw_state = [&](cairo_t* cr, const DrawnState& st) {
        draw_bin_picture(cr, map, run.scenario, st.bin, run.initial, run.bonds, picture);
    };

    const fs::path pictures = dir / "pictures", plots = dir / "plots";
    fs::create_directories(pictures);
    fs::create_directories(plots);
    std::vector<fs::path> written;
    const std::size_t snapshots = run.snapshot_count();
    for (const ImageFormat format : formats(options)) {
        for (const DrawnState& st : run.states)
            written.push_back(write_image(pictures / st.stem, format, map.width_px, map.height_px,
                                          [&](cairo_t* cr) { draw_state(cr, st); }));
        if (snapshots > 0) {
            const double panel_w = kStripScale * map.width_px, panel_h = kStripScale * map.height_px;
            const int height = static_cast<int>(std::ceil(snapshots * (panel_h + kStripGap_px) - kStripGap_px));
            written.push_back(write_image(pictures / "strip", format, static_cast<int>(std::ceil(panel_w)), height,
                                          [&](cairo_t* cr) {
                                              for (std::size_t k = 0; k < snapshots; ++k) {
                                                  cairo_save(cr);
                                                  cairo_translate(cr, 0.0, k * (panel_h + kStripGap_px));
                                                  cairo_scale(cr, kStripScale, kStripScale);
                                                  draw_state(cr, run.states[k]);
                                                  cairo_restore(cr);
                                              }
                                          }));
        }
        const auto plotted =
            write_run_plots(plots, format, run.scenario, run.timeseries, run.initial, run.final_state().discs);
        written.insert(written.end(), plotted.begin(), plotted.end());
    }
    return written;
}

}  // namespace soilbin::pictures
