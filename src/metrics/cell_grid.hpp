#pragma once
// A grid of square cells over the bed, and the bonds counted in it: each bond
// sits in the cell holding its midpoint at bonding time (docs/metrics.md).
#include <cstddef>
#include <vector>

#include "geometry/vec2.hpp"
#include "pictures/results_files.hpp"

namespace soilbin::metrics {

struct CellGrid {
    Vec2 origin_m{};  // lower left corner of cell (0, 0)
    double cell_m = 0.01;
    int nx = 0, ny = 0;
    std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
    std::size_t index(int ix, int iy) const {
        return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(ix);
    }
    // The cell holding p, or -1 if p lies outside the grid.
    long cell_of(Vec2 p) const;
    Vec2 centre(std::size_t cell) const;
    int column(std::size_t cell) const { return static_cast<int>(cell % static_cast<std::size_t>(nx)); }
    int row(std::size_t cell) const { return static_cast<int>(cell / static_cast<std::size_t>(nx)); }
};

// Cells of about cell_m across [-width_m / 2, width_m / 2] (as the surface
// profile's bins), from the lowest disc bottom to the highest disc top of both states.
CellGrid grid_over(const pictures::DiscPositions& initial, const pictures::DiscPositions& final, double width_m,
                   double cell_m = 0.01);

struct BondCounts {
    std::vector<int> total, broken;  // per cell
};
BondCounts count_bonds(const CellGrid& grid, const pictures::DiscPositions& initial,
                       const std::vector<pictures::SavedBond>& bonds);

// The positions (midpoints at bonding time) of the broken bonds, in any mode:
// the failure plane is fitted through those on the zone's outer boundary.
std::vector<Vec2> broken_bond_positions(const pictures::DiscPositions& initial,
                                        const std::vector<pictures::SavedBond>& bonds);

// A cell fails when it holds at least one bond and the broken share of its bonds is >= threshold.
std::vector<bool> failed_cells(const BondCounts& counts, double threshold = 0.5);

}  // namespace soilbin::metrics
