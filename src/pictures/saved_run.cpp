#include "pictures/saved_run.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "motion/motion.hpp"
#include "scenario/load_scenario.hpp"

namespace soilbin::pictures {

namespace fs = std::filesystem;

namespace {

constexpr int kBinWidth_px = 2000, kMargin_px = 30;
constexpr double kCaptionBand_px = 90.0, kBelowFloor_px = 20.0;

double highest_point_m(const Scenario& s, const std::vector<DrawnState>& states) {
    double top = 0.0;
    for (const DrawnState& st : states) {
        for (std::size_t k = 0; k < st.discs.size(); ++k) top = std::max(top, st.discs.centre_m[k].y + st.discs.r_m[k]);
        for (std::size_t t = 0; t < s.tools.size(); ++t)
            for (const ConvexPiece& piece : s.tools[t].pieces)
                for (const Vec2 v : piece.vertices_m) top = std::max(top, v.y + st.bin.tool_offsets_m[t].y);
    }
    return top;
}

void check_matches(const DiscPositions& discs, const DiscPositions& initial, const fs::path& file) {
    if (discs.size() != initial.size())
        throw std::runtime_error(file.string() + ": " + std::to_string(discs.size()) +
                                 " discs, particles_initial.csv " + std::to_string(initial.size()));
}

// The simulated end time: summary.json, else the last timeseries row.
double end_time_s(const fs::path& dir, const Timeseries& timeseries, const Scenario& s) {
    std::ifstream in(dir / "summary.json");
    if (in) {
        const auto summary = nlohmann::json::parse(in, nullptr, false);
        if (summary.is_object() && summary.contains("simulated_time_s"))
            return summary["simulated_time_s"].get<double>();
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

}  // namespace

PixelMap picture_map(const BinSettings& bin, double highest_m) {
    const double px_per_m = kBinWidth_px / bin.width_m;
    return bin_pixel_map(bin.width_m, kBinWidth_px, kMargin_px, highest_m + kCaptionBand_px / px_per_m,
                         -bin.depth_m - kBelowFloor_px / px_per_m);
}

SavedRun read_saved_run(const fs::path& dir) {
    SavedRun run;
    run.scenario = load_scenario(dir / "scenario.toml");
    run.initial = read_particles(dir / "particles_initial.csv");
    run.bonds = read_bonds(dir / "bonds_final.csv");
    for (const SavedBond& b : run.bonds)
        if (b.i >= run.initial.size() || b.j >= run.initial.size())
            throw std::runtime_error((dir / "bonds_final.csv").string() + ": a bond names disc " +
                                     std::to_string(std::max(b.i, b.j)) + " of " + std::to_string(run.initial.size()));
    run.timeseries = read_timeseries(dir / "timeseries.csv");

    const fs::path index = dir / "snapshots" / "index.json";
    if (fs::exists(index)) {
        for (const SnapshotEntry& e : read_snapshot_index(index)) {
            DrawnState st;
            st.discs = read_particles(dir / "snapshots" / e.file);
            check_matches(st.discs, run.initial, dir / "snapshots" / e.file);
            st.bin.time_s = e.time_s;
            st.bin.tool_offsets_m = offsets_by_tool(run.scenario, e);
            st.stem = fs::path(e.file).stem().string();
            if (st.stem.rfind("particles_", 0) == 0) st.stem.replace(0, 10, "snapshot_");
            run.states.push_back(std::move(st));
        }
    }
    DrawnState final_state;
    final_state.discs = read_particles(dir / "particles_final.csv");
    check_matches(final_state.discs, run.initial, dir / "particles_final.csv");
    final_state.bin.time_s = end_time_s(dir, run.timeseries, run.scenario);
    for (const ToolSettings& tool : run.scenario.tools)
        final_state.bin.tool_offsets_m.push_back(motion_offset_m(tool.motion, final_state.bin.time_s));
    final_state.stem = "final";
    run.states.push_back(std::move(final_state));
    for (DrawnState& st : run.states) st.bin.discs = &st.discs;
    run.map = picture_map(run.scenario.bin, highest_point_m(run.scenario, run.states));
    return run;
}

}  // namespace soilbin::pictures
