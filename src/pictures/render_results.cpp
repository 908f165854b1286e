#include "pictures/render_results.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <stdexcept>

#include "pictures/image_file.hpp"
#include "pictures/run_plots.hpp"
#include "pictures/saved_run.hpp"
#include "pictures/zone_outlines.hpp"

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

// The 99th percentile of `values`, rounded up to 1, 2 or 5 times a power of
// ten, and no less than `floor`.
double nice_full_scale(std::vector<double> values, double floor) {
    if (values.empty()) return floor;
    const auto at = values.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), at, values.end());
    const double v = std::max(*at, floor);
    const double power = std::pow(10.0, std::floor(std::log10(v)));
    for (const double m : {1.0, 2.0, 5.0})
        if (m * power >= v) return m * power;
    return 10.0 * power;
}

// Runs the jobs on the OpenMP threads (each writes its own files, and cairo
// draws on separate surfaces independently) and returns what they wrote, in
// the jobs' order. If any throws, the first in that order is rethrown once all
// have ended.
using Job = std::function<std::vector<fs::path>()>;
std::vector<fs::path> run_jobs(const std::vector<Job>& jobs) {
    std::vector<std::vector<fs::path>> written(jobs.size());
    std::vector<std::exception_ptr> failed(jobs.size());
    const auto n = static_cast<std::ptrdiff_t>(jobs.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        try {
            written[k] = jobs[k]();
        } catch (...) {
            failed[k] = std::current_exception();
        }
    }
    std::vector<fs::path> all;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
        if (failed[k]) std::rethrow_exception(failed[k]);
        all.insert(all.end(), written[k].begin(), written[k].end());
    }
    return all;
}

}  // namespace

PictureOptions picture_options(const RenderOptions& options, const SavedRun& run) {
    PictureOptions picture;
    picture.colour_modes = options.colour_modes;
    picture.colour_displacement = options.colour_displacement;
    picture.displacement_full_scale_m = displacement_full_scale_m(run.initial, run.final_state().discs);
    picture.colour_speed = options.colour_speed;
    if (options.colour_speed) picture.speed_full_scale_m_per_s = speed_full_scale_m_per_s(run);
    if (options.failure_zones) picture.zones = zone_outlines(run);
    return picture;
}

double speed_full_scale_m_per_s(const SavedRun& run) {
    std::vector<double> speeds;
    for (const DrawnState& st : run.states) {
        if (!st.discs.has_velocities())
            throw std::runtime_error("the particle file of " + st.stem +
                                     " has no vx_m_per_s, vy_m_per_s columns: colouring by speed needs them");
        for (const Vec2 v : st.discs.velocity_m_per_s) speeds.push_back(length(v));
    }
    return nice_full_scale(std::move(speeds), 1e-3);
}

double displacement_full_scale_m(const DiscPositions& initial, const DiscPositions& final_discs) {
    std::vector<double> d;
    for (std::size_t k = 0; k < std::min(initial.size(), final_discs.size()); ++k)
        d.push_back(length(final_discs.centre_m[k] - initial.centre_m[k]));
    if (d.empty()) return 1e-3;
    return nice_full_scale(std::move(d), 1e-4);
}

std::vector<fs::path> render_results(const fs::path& dir, const RenderOptions& options) {
    const SavedRun run = read_saved_run(dir);
    const PictureOptions final_picture = picture_options(options, run);
    // The zones are measured at the end: the snapshots are drawn without them.
    PictureOptions snapshot_picture = final_picture;
    snapshot_picture.zones.clear();
    const PixelMap& map = run.map;
    auto draw_state = [&](cairo_t* cr, const DrawnState& st) {
        draw_bin_picture(cr, map, run.scenario, st.bin, run.initial, run.bonds,
                         &st == &run.final_state() ? final_picture : snapshot_picture);
    };

    const fs::path pictures = dir / "pictures", plots = dir / "plots";
    fs::create_directories(pictures);
    fs::create_directories(plots);
    // The strip, the longest job, goes first so that the others fill in around it.
    std::vector<Job> jobs;
    const std::size_t snapshots = run.snapshot_count();
    for (const ImageFormat format : formats(options)) {
        if (snapshots > 0)
            jobs.push_back([&, format] {
                const double panel_w = kStripScale * map.width_px, panel_h = kStripScale * map.height_px;
                const int height = static_cast<int>(std::ceil(snapshots * (panel_h + kStripGap_px) - kStripGap_px));
                return std::vector<fs::path>{write_image(
                    pictures / "strip", format, static_cast<int>(std::ceil(panel_w)), height, [&](cairo_t* cr) {
                        for (std::size_t k = 0; k < snapshots; ++k) {
                            cairo_save(cr);
                            cairo_translate(cr, 0.0, k * (panel_h + kStripGap_px));
                            cairo_scale(cr, kStripScale, kStripScale);
                            draw_state(cr, run.states[k]);
                            cairo_restore(cr);
                        }
                    })};
            });
        for (const DrawnState& st : run.states)
            jobs.push_back([&, format] {
                return std::vector<fs::path>{write_image(pictures / st.stem, format, map.width_px, map.height_px,
                                                         [&](cairo_t* cr) { draw_state(cr, st); })};
            });
        jobs.push_back([&, format] {
            return write_run_plots(plots, format, run.scenario, run.timeseries, run.initial, run.final_state().discs,
                                   run.bonds);
        });
    }
    return run_jobs(jobs);
}

}  // namespace soilbin::pictures
