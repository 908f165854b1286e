#include "metrics/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace soilbin::metrics {

long CellGrid::cell_of(Vec2 p) const {
    const double cx = std::floor((p.x - origin_m.x) / cell_m);
    const double cy = std::floor((p.y - origin_m.y) / cell_m);
    if (cx < 0 || cy < 0 || cx >= nx || cy >= ny) return -1;
    return static_cast<long>(index(static_cast<int>(cx), static_cast<int>(cy)));
}

Vec2 CellGrid::centre(std::size_t cell) const {
    return {origin_m.x + (column(cell) + 0.5) * cell_m, origin_m.y + (row(cell) + 0.5) * cell_m};
}

CellGrid grid_over(const pictures::DiscPositions& initial, const pictures::DiscPositions& final, double width_m,
                   double cell_m) {
    CellGrid g;
    g.nx = static_cast<int>(std::max(1.0, std::round(width_m / cell_m)));
    g.cell_m = width_m / g.nx;  // the same bins as pictures::surface_profile
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto* d : {&initial, &final})
        for (std::size_t k = 0; k < d->size(); ++k) {
            lo = std::min(lo, d->centre_m[k].y - d->r_m[k]);
            hi = std::max(hi, d->centre_m[k].y + d->r_m[k]);
        }
    if (!(hi > lo)) lo = 0.0, hi = g.cell_m;
    g.origin_m = {-0.5 * width_m, lo};
    g.ny = std::max(1, static_cast<int>(std::ceil((hi - lo) / g.cell_m)));
    return g;
}

BondCounts count_bonds(const CellGrid& grid, const pictures::DiscPositions& initial,
                       const std::vector<pictures::SavedBond>& bonds) {
    BondCounts c;
    c.total.assign(grid.size(), 0);
    c.broken.assign(grid.size(), 0);
    for (const pictures::SavedBond& b : bonds) {
        const long cell = grid.cell_of(0.5 * (initial.centre_m[b.i] + initial.centre_m[b.j]));
        if (cell < 0) continue;
        ++c.total[static_cast<std::size_t>(cell)];
        if (b.mode != bonds::FailureMode::none) ++c.broken[static_cast<std::size_t>(cell)];
    }
    return c;
}

std::vector<Vec2> broken_bond_positions(const pictures::DiscPositions& initial,
                                        const std::vector<pictures::SavedBond>& bonds) {
    std::vector<Vec2> positions;
    for (const pictures::SavedBond& b : bonds)
        if (b.mode != bonds::FailureMode::none)
            positions.push_back(0.5 * (initial.centre_m[b.i] + initial.centre_m[b.j]));
    return positions;
}

std::vector<bool> failed_cells(const BondCounts& counts, double threshold) {
    std::vector<bool> failed(counts.total.size(), false);
    for (std::size_t k = 0; k < failed.size(); ++k)
        failed[k] = counts.total[k] > 0 && counts.broken[k] >= threshold * counts.total[k];
    return failed;
}

}  // namespace soilbin::metrics
