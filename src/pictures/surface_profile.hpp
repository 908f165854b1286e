#pragma once
// The soil surface along x: in each bin of about 1 cm, the highest disc top
// (y + r) of the discs whose centres lie in it. Discs thrown clear of the bed
// count too; the profile is what a laser profiler would see from above.
#include <vector>

#include "pictures/results_files.hpp"

namespace soilbin::pictures {

struct SurfaceProfile {
    std::vector<double> x_m;    // the centre of each bin
    std::vector<double> top_m;  // NaN for a bin without discs
};

// Bins of width_m / round(width_m / bin_m) across [-width_m / 2, width_m / 2].
SurfaceProfile surface_profile(const DiscPositions& discs, double width_m, double bin_m = 0.01);

}  // namespace soilbin::pictures
