#pragma once
// The failure zone of a tool: the 4-connected region of failed cells that
// touches the tool at its start pose (docs/metrics.md).
#include <vector>

#include "metrics/cell_grid.hpp"

namespace soilbin::metrics {

struct FailureZone {
    std::vector<std::size_t> cells;     // the zone's cells, in grid order
    std::vector<std::size_t> boundary;  // its cells with a 4-neighbour outside the zone (or the grid edge)
    double area_m2 = 0.0;
    int bonds = 0, bonds_broken = 0;  // bonds whose midpoint lies in the zone
    double broken_fraction() const { return bonds > 0 ? static_cast<double>(bonds_broken) / bonds : 0.0; }
};

// Seeds: the cells whose centre lies within one cell size of any piece (convex, counter-clockwise).
std::vector<bool> cells_touching(const CellGrid& grid, const std::vector<std::vector<Vec2>>& pieces_m);

// The union of the 4-connected components of `failed` that hold a seed cell.
FailureZone failure_zone(const CellGrid& grid, const std::vector<bool>& failed, const std::vector<bool>& seeds,
                         const BondCounts& counts);

}  // namespace soilbin::metrics
