#include "metrics/surface_heave.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "pictures/surface_profile.hpp"

namespace soilbin::metrics {

SurfaceHeave surface_heave(const CellGrid& grid, const FailureZone& zone, const pictures::DiscPositions& initial,
                           const pictures::DiscPositions& final, double width_m) {
    const auto before = pictures::surface_profile(initial, width_m, grid.cell_m);
    const auto after = pictures::surface_profile(final, width_m, grid.cell_m);
    std::set<int> columns;
    for (std::size_t c : zone.cells) columns.insert(grid.column(c));
    SurfaceHeave h;
    for (std::size_t b = 0; b < before.x_m.size(); ++b) {
        const int column = static_cast<int>(std::floor((before.x_m[b] - grid.origin_m.x) / grid.cell_m));
        if (!columns.count(column) || std::isnan(before.top_m[b]) || std::isnan(after.top_m[b])) continue;
        h.x_m.push_back(before.x_m[b]);
        h.rise_m.push_back(after.top_m[b] - before.top_m[b]);
    }
    if (!h.rise_m.empty()) {
        h.max_m = *std::max_element(h.rise_m.begin(), h.rise_m.end());
        double sum = 0.0;
        for (double r : h.rise_m) sum += r;
        h.mean_m = sum / static_cast<double>(h.rise_m.size());
    }
    return h;
}

}  // namespace soilbin::metrics
