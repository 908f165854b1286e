#include "pictures/surface_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace soilbin::pictures {

SurfaceProfile surface_profile(const DiscPositions& discs, double width_m, double bin_m) {
    const auto bins = static_cast<std::size_t>(std::max(1.0, std::round(width_m / bin_m)));
    const double step_m = width_m / static_cast<double>(bins);
    SurfaceProfile p;
    p.top_m.assign(bins, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t b = 0; b < bins; ++b) p.x_m.push_back(-0.5 * width_m + (static_cast<double>(b) + 0.5) * step_m);
    for (std::size_t k = 0; k < discs.size(); ++k) {
        const double column = std::floor((discs.centre_m[k].x + 0.5 * width_m) / step_m);
        const auto b = static_cast<std::size_t>(std::clamp(column, 0.0, static_cast<double>(bins - 1)));
        const double top = discs.centre_m[k].y + discs.r_m[k];
        if (std::isnan(p.top_m[b]) || top > p.top_m[b]) p.top_m[b] = top;
    }
    return p;
}

}  // namespace soilbin::pictures
