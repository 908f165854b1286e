#include "metrics/failure_metrics.hpp"

#include "metrics/cell_grid.hpp"
#include "metrics/failure_zone.hpp"
#include "metrics/loosening.hpp"
#include "metrics/plane_angle.hpp"
#include "metrics/surface_heave.hpp"
#include "metrics/tool_power.hpp"

namespace soilbin::metrics {

namespace {
nlohmann::json or_null(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

nlohmann::json points_json(const std::vector<Vec2>& points) {
    nlohmann::json a = nlohmann::json::array();
    for (const Vec2& p : points) a.push_back({p.x, p.y});
    return a;
}
}  // namespace

nlohmann::json failure_metrics(const MetricsInput& in, const MetricsSettings& settings) {
    const CellGrid grid = grid_over(in.initial, in.final, in.bin_width_m, settings.cell_m);
    const BondCounts counts = count_bonds(grid, in.initial, in.bonds);
    const std::vector<bool> failed = failed_cells(counts, settings.failed_threshold);
    const std::vector<Vec2> broken = broken_bond_positions(in.initial, in.bonds);
    std::vector<bool> in_any_zone(grid.size(), false);

    nlohmann::json zones = nlohmann::json::array(), planes = nlohmann::json::array(), heaves = nlohmann::json::array(),
                   loose = nlohmann::json::array(), tools = nlohmann::json::array();
    for (const ToolAtStart& tool : in.tools) {
        const FailureZone zone = failure_zone(grid, failed, cells_touching(grid, tool.pieces_m), counts);
        for (std::size_t c : zone.cells) in_any_zone[c] = true;
        std::vector<Vec2> outline;
        for (std::size_t c : zone.boundary) outline.push_back(grid.centre(c));
        zones.push_back({{"tool", tool.name},
                         {"area_m2", zone.area_m2},
                         {"cells", zone.cells.size()},
                         {"bonds", zone.bonds},
                         {"bonds_broken", zone.bonds_broken},
                         {"broken_fraction", zone.broken_fraction()},
                         {"outline_m", points_json(outline)}});

        const FailurePlane plane = failure_plane(grid, zone, tool.pieces_m, broken);
        const char* sides[3] = {"left", "over", "right"};
        planes.push_back({{"tool", tool.name},
                          {"angle_deg", or_null(plane.angle_deg)},
                          {"enclosing_deg", or_null(plane.enclosing_deg)},
                          {"enclosing_widening_per_rise", or_null(plane.enclosing_widening_per_rise)},
                          {"outer_side", plane.angle_deg ? nlohmann::json(plane.angle_is_left ? "left" : "right")
                                                         : nlohmann::json(nullptr)},
                          {"outer_widening_per_rise", or_null(plane.outer_widening_per_rise)},
                          {"inner_deg", or_null(plane.inner_deg)},
                          {"tool_side", sides[plane.tool_side + 1]},
                          {"left_deg", or_null(plane.left_deg)},
                          {"right_deg", or_null(plane.right_deg)}});

        const SurfaceHeave heave = surface_heave(grid, zone, in.initial, in.final, in.bin_width_m);
        heaves.push_back({{"tool", tool.name},
                          {"max_m", heave.max_m},
                          {"mean_m", heave.mean_m},
                          {"profile", {{"x_m", heave.x_m}, {"rise_m", heave.rise_m}}}});

        const Loosening l = loosening(grid, zone, in.initial, in.final);
        loose.push_back({{"tool", tool.name},
                         {"porosity_initial", l.porosity_initial},
                         {"porosity_final", l.porosity_final},
                         {"porosity_increase", l.porosity_increase()},
                         {"void_area_initial_m2", l.void_area_initial_m2},
                         {"void_area_final_m2", l.void_area_final_m2},
                         {"void_area_increase_m2", l.void_area_increase_m2()}});

        tools.push_back({{"tool", tool.name},
                         {"work_J", tool.work_J},
                         {"motion_time_s", motion_time_in_run_s(tool.motion, in.simulated_time_s)},
                         {"mean_power_W", or_null(mean_power_W(tool.work_J, tool.motion, in.simulated_time_s))}});
    }

    long outside = 0, outside_broken = 0;
    for (std::size_t c = 0; c < grid.size(); ++c)
        if (!in_any_zone[c]) outside += counts.total[c], outside_broken += counts.broken[c];

    return {{"cell_m", grid.cell_m},
            {"failed_cell_threshold", settings.failed_threshold},
            {"failure_zones", zones},
            {"failure_plane_angle_deg", planes},
            {"surface_heave_m", heaves},
            {"loosening", loose},
            {"undisturbed_bonds", outside},
            {"undisturbed_broken_fraction",
             outside > 0 ? nlohmann::json(static_cast<double>(outside_broken) / outside) : nlohmann::json(nullptr)},
            {"tools", tools}};
}

}  // namespace soilbin::metrics
