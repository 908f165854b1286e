#include "pictures/render_results.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "motion/motion.hpp"
#include "pictures/image_file.hpp"
#include "pictures/results_files.hpp"
#include "pictures/run_plots.hpp"
#include "scenario/load_scenario.hpp"

namespace soilbin::pictures {

namespace fs = std::filesystem;

namespace {

constexpr int kBinWidth_px = 2000, kMargin_px = 30;
constexpr double kCaptionBand_px = 90.0, kBelowFloor_px = 20.0;
constexpr double kStripScale = 0.5;  // each strip panel at half size
constexpr int kStripGap_px = 12;

struct State {
    BinState bin;
    std::string stem;             // file name without extension
    DiscPositions discs;          // owned here; bin.discs points at it
};

double highest_point_m(const Scenario& s, const std::vector<State>& states) {
    double top = 0.0;
    for (const State& st : states) {
        for (std::size_t k = 0; k < st.discs.size(); ++k) top = std::max(top, st.discs.centre_m[k].y + st.discs.r_m[k]);
        for (std::size_t t = 0; t < s.tools.size(); ++t)
            for (const ConvexPiece& piece : s.tools[t].pieces)
                for (const Vec2 v : piece.vertices_m) top = std::max(top, v.y + st.bin.tool_offsets_m[t].y);
    }
    return top;
}

void check_matches(const DiscPositions& discs, const DiscPositions& initial, const fs::path& file) {
    if (discs.size() != initial.size())
        throw std::runtime_error(file.string() + ": " + std::to_string(discs.size()) + " discs, particles_initial.csv " +
                                 std::to_string(initial.size()));
}

// The simulated end time: summary.json, else the last timeseries row.
double end_time_s(const fs::path& dir, const Timeseries& timeseries, const Scenario& s) {
    std::ifstream in(dir / "summary.json");
    if (in) {
        const auto summary = nlohmann::json::parse(in, nullptr, false);
        if (summary.is_object() && summary.contains("simulated_time_s")) return summary["simulated_time_s"].get<double>();
    }
    if (timeseries.has("time_s") && !timeseries.column("time_s").empty()) return timeseries.column("time_s").back();
    return s.run.duration_s;
}

std::vector<Vec2> offsets_by_tool(const Scenario& s, const SnapshotEntry& e) {
    std::vector<Vec2> offsets;
    for (const ToolSettings& tool : s.tools) {
        Vec2 offset = motion_offset_m(tool.motion, e.time_s);  // a tool the index does not name
        for (const auto& [name, saved] : e.tool_offsets_m)
            if (name == tool.name) offset = saved;
        offsets.push_back(offset);
    }
    return offsets;
}

std::vector<ImageFormat> formats(const RenderOptions& o) {
    std::vector<ImageFormat> f{ImageFormat::png};
    if (o.svg) f.push_back(ImageFormat::svg);
    if (o.pdf) f.push_back(ImageFormat::pdf);
    return f;
}

}  // namespace

PixelMap picture_map(const BinSettings& bin, double highest_m) {
    const double px_per_m = kBinWidth_px / bin.width_m;
    return bin_pixel_map(bin.width_m, kBinWidth_px, kMargin_px, highest_m + kCaptionBand_px / px_per_m,
                         -bin.depth_m - kBelowFloor_px / px_per_m);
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
    const Scenario scenario = load_scenario(dir / "scenario.toml");
    const DiscPositions initial = read_particles(dir / "particles_initial.csv");
    const std::vector<SavedBond> bonds = read_bonds(dir / "bonds_final.csv");
    for (const SavedBond& b : bonds)
        if (b.i >= initial.size() || b.j >= initial.size())
            throw std::runtime_error((dir / "bonds_final.csv").string() + ": a bond names disc " +
                                     std::to_string(std::max(b.i, b.j)) + " of " + std::to_string(initial.size()));
    const Timeseries timeseries = read_timeseries(dir / "timeseries.csv");

    std::vector<State> states;  // the snapshots, then the final state
    const fs::path index = dir / "snapshots" / "index.json";
    if (fs::exists(index)) {
        for (const SnapshotEntry& e : read_snapshot_index(index)) {
            State st;
            st.discs = read_particles(dir / "snapshots" / e.file);
            check_matches(st.discs, initial, dir / "snapshots" / e.file);
            st.bin.time_s = e.time_s;
            st.bin.tool_offsets_m = offsets_by_tool(scenario, e);
            st.stem = fs::path(e.file).stem().string();
            if (st.stem.rfind("particles_", 0) == 0) st.stem.replace(0, 10, "snapshot_");
            states.push_back(std::move(st));
        }
    }
    State final_state;
    final_state.discs = read_particles(dir / "particles_final.csv");
    check_matches(final_state.discs, initial, dir / "particles_final.csv");
    final_state.bin.time_s = end_time_s(dir, timeseries, scenario);
    for (const ToolSettings& tool : scenario.tools)
        final_state.bin.tool_offsets_m.push_back(motion_offset_m(tool.motion, final_state.bin.time_s));
    final_state.stem = "final";
    states.push_back(std::move(final_state));
    for (State& st : states) st.bin.discs = &st.discs;

    PictureOptions picture;
    picture.colour_modes = options.colour_modes;
    picture.colour_displacement = options.colour_displacement;
    picture.displacement_full_scale_m = displacement_full_scale_m(initial, states.back().discs);
    const PixelMap map = picture_map(scenario.bin, highest_point_m(scenario, states));
    auto draw_state = [&](cairo_t* cr, const State& st) {
        draw_bin_picture(cr, map, scenario, st.bin, initial, bonds, picture);
    };

    const fs::path pictures = dir / "pictures", plots = dir / "plots";
    fs::create_directories(pictures);
    fs::create_directories(plots);
    std::vector<fs::path> written;
    const std::size_t snapshots = states.size() - 1;
    for (const ImageFormat format : formats(options)) {
        for (const State& st : states)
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
                                                  draw_state(cr, states[k]);
                                                  cairo_restore(cr);
                                              }
                                          }));
        }
        const auto plotted = write_run_plots(plots, format, scenario, timeseries, initial, states.back().discs);
        written.insert(written.end(), plotted.begin(), plotted.end());
    }
    return written;
}

}  // namespace soilbin::pictures
