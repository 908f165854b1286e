#pragma once
// Loosening of a zone (docs/metrics.md): its 2D porosity, 1 - (area of the
// discs whose centre lies in its cells) / (area of its cells), at bonding time
// and at the end, over the same fixed cells.
#include "metrics/failure_zone.hpp"

namespace soilbin::metrics {

struct Loosening {
    double porosity_initial = 0.0, porosity_final = 0.0;
    double void_area_initial_m2 = 0.0, void_area_final_m2 = 0.0;
    double porosity_increase() const { return porosity_final - porosity_initial; }
    double void_area_increase_m2() const { return void_area_final_m2 - void_area_initial_m2; }
};

// Disc area (m^2) per cell, each disc counted whole in the cell of its centre.
std::vector<double> disc_area_per_cell(const CellGrid& grid, const pictures::DiscPositions& discs);

Loosening loosening(const CellGrid& grid, const FailureZone& zone, const pictures::DiscPositions& initial,
                    const pictures::DiscPositions& final);

}  // namespace soilbin::metrics
