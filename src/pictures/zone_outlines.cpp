#include "pictures/zone_outlines.hpp"

#include <algorithm>

#include "metrics/failure_metrics.hpp"
#include "metrics/metrics_input.hpp"

namespace soilbin::pictures {

std::vector<std::pair<Vec2, Vec2>> zone_edges_m(const metrics::CellGrid& grid, const metrics::FailureZone& zone) {
    std::vector<bool> in(grid.size(), false);
    for (const std::size_t c : zone.cells) in[c] = true;
    auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < grid.nx && y < grid.ny && in[grid.index(x, y)]; };
    std::vector<std::pair<Vec2, Vec2>> edges;
    const double h = grid.cell_m;
    for (const std::size_t c : zone.boundary) {
        const int x = grid.column(c), y = grid.row(c);
        const Vec2 lo = grid.origin_m + Vec2{x * h, y * h}, hi = lo + Vec2{h, h};
        if (!inside(x - 1, y)) edges.push_back({lo, {lo.x, hi.y}});
        if (!inside(x + 1, y)) edges.push_back({{hi.x, lo.y}, hi});
        if (!inside(x, y - 1)) edges.push_back({lo, {hi.x, lo.y}});
        if (!inside(x, y + 1)) edges.push_back({{lo.x, hi.y}, hi});
    }
    return edges;
}

void set_plane(ZoneOutline& outline, const metrics::FailurePlane& plane) {
    if (!plane.enclosing_widening_per_rise) return;
    const double outward = plane.angle_is_left ? -1.0 : 1.0, rise = plane.enclosing_top_y_m - plane.enclosing_from_m.y;
    outline.has_plane = true;
    outline.plane_from_m = plane.enclosing_from_m;
    outline.plane_to_m = plane.enclosing_from_m + Vec2{outward * *plane.enclosing_widening_per_rise * rise, rise};
}

std::vector<ZoneOutline> zone_outlines(const SavedRun& run) {
    // As failure_metrics() does, on the same files, with the same settings.
    const metrics::MetricsSettings settings;
    const DiscPositions& final_discs = run.final_state().discs;
    const metrics::CellGrid grid =
        metrics::grid_over(run.initial, final_discs, run.scenario.bin.width_m, settings.cell_m);
    const metrics::BondCounts counts = metrics::count_bonds(grid, run.initial, run.bonds);
    const std::vector<bool> failed = metrics::failed_cells(counts, settings.failed_threshold);
    const std::vector<Vec2> broken = metrics::broken_bond_positions(run.initial, run.bonds);
    std::vector<ZoneOutline> outlines;
    for (const metrics::ToolAtStart& tool : metrics::tools_at_start_pose(run.scenario)) {
        const metrics::FailureZone zone =
            metrics::failure_zone(grid, failed, metrics::cells_touching(grid, tool.pieces_m), counts);
        ZoneOutline outline;
        outline.edges_m = zone_edges_m(grid, zone);
        const metrics::FailurePlane plane = metrics::failure_plane(grid, zone, tool.pieces_m, broken);
        set_plane(outline, plane);
        outlines.push_back(std::move(outline));
    }
    return outlines;
}

}  // namespace soilbin::pictures
