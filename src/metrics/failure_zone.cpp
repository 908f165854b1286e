#include "metrics/failure_zone.hpp"

#include <algorithm>

#include "geometry/convex_polygon.hpp"

namespace soilbin::metrics {

std::vector<bool> cells_touching(const CellGrid& grid, const std::vector<std::vector<Vec2>>& pieces_m) {
    std::vector<bool> seeds(grid.size(), false);
    for (std::size_t c = 0; c < grid.size(); ++c)
        for (const auto& piece : pieces_m)
            if (closest_surface(piece, Vec2{}, grid.centre(c)).gap_m <= grid.cell_m) {
                seeds[c] = true;
                break;
            }
    return seeds;
}

FailureZone failure_zone(const CellGrid& grid, const std::vector<bool>& failed, const std::vector<bool>& seeds,
                         const BondCounts& counts) {
    std::vector<bool> in(grid.size(), false);
    std::vector<std::size_t> stack;
    for (std::size_t c = 0; c < grid.size(); ++c)
        if (seeds[c] && failed[c]) in[c] = true, stack.push_back(c);
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    while (!stack.empty()) {
        const std::size_t c = stack.back();
        stack.pop_back();
        for (int n = 0; n < 4; ++n) {
            const int x = grid.column(c) + dx[n], y = grid.row(c) + dy[n];
            if (x < 0 || y < 0 || x >= grid.nx || y >= grid.ny) continue;
            const std::size_t m = grid.index(x, y);
            if (failed[m] && !in[m]) in[m] = true, stack.push_back(m);
        }
    }
    FailureZone z;
    for (std::size_t c = 0; c < grid.size(); ++c) {
        if (!in[c]) continue;
        z.cells.push_back(c);
        z.bonds += counts.total[c];
        z.bonds_broken += counts.broken[c];
        bool edge = false;
        for (int n = 0; n < 4 && !edge; ++n) {
            const int x = grid.column(c) + dx[n], y = grid.row(c) + dy[n];
            edge = x < 0 || y < 0 || x >= grid.nx || y >= grid.ny || !in[grid.index(x, y)];
        }
        if (edge) z.boundary.push_back(c);
    }
    z.area_m2 = static_cast<double>(z.cells.size()) * grid.cell_m * grid.cell_m;
    return z;
}

}  // namespace soilbin::metrics
