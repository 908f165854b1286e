#pragma once
// The rise of the soil surface over a zone (docs/metrics.md): the surface of
// pictures::surface_profile at the end minus the one at bonding time, in the
// profile bins whose centre lies over one of the zone's columns.
#include <vector>

#include "metrics/failure_zone.hpp"

namespace soilbin::metrics {

struct SurfaceHeave {
    std::vector<double> x_m, rise_m;  // the bins over the zone with discs in both states
    double max_m = 0.0, mean_m = 0.0;
};

SurfaceHeave surface_heave(const CellGrid& grid, const FailureZone& zone, const pictures::DiscPositions& initial,
                           const pictures::DiscPositions& final, double width_m);

}  // namespace soilbin::metrics
