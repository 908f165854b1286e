#include "metrics/loosening.hpp"

#include <numbers>

namespace soilbin::metrics {

std::vector<double> disc_area_per_cell(const CellGrid& grid, const pictures::DiscPositions& discs) {
    std::vector<double> area(grid.size(), 0.0);
    for (std::size_t k = 0; k < discs.size(); ++k) {
        const long cell = grid.cell_of(discs.centre_m[k]);
        if (cell >= 0) area[static_cast<std::size_t>(cell)] += std::numbers::pi * discs.r_m[k] * discs.r_m[k];
    }
    return area;
}

Loosening loosening(const CellGrid& grid, const FailureZone& zone, const pictures::DiscPositions& initial,
                    const pictures::DiscPositions& final) {
    Loosening l;
    if (zone.cells.empty()) return l;
    const auto before = disc_area_per_cell(grid, initial);
    const auto after = disc_area_per_cell(grid, final);
    double solid_before = 0.0, solid_after = 0.0;
    for (std::size_t c : zone.cells) solid_before += before[c], solid_after += after[c];
    l.void_area_initial_m2 = zone.area_m2 - solid_before;
    l.void_area_final_m2 = zone.area_m2 - solid_after;
    l.porosity_initial = l.void_area_initial_m2 / zone.area_m2;
    l.porosity_final = l.void_area_final_m2 / zone.area_m2;
    return l;
}

}  // namespace soilbin::metrics
