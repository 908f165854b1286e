#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "geometry/rigid_surfaces.hpp"
#include "packing/element_types.hpp"
#include "packing/packing.hpp"

namespace soilbin {

namespace {

std::vector<Vec2> lattice_sites(const Scenario& s) {
    const PackingSettings& p = s.packing;
    const double d_max = *std::max_element(p.diameters_m.begin(), p.diameters_m.end());
    const double spacing = p.spacing_m > 0.0 ? p.spacing_m : d_max;
    const double row_height = spacing * std::sqrt(3.0) / 2.0;
    const double half_width = 0.5 * s.bin.width_m;
    const double y_floor = -s.bin.depth_m;
    const double y_top = y_floor + p.fill_height_m;
    std::vector<Vec2> sites;
    for (int row = 0;; ++row) {
        const double y = y_floor + 0.5 * d_max + row * row_height;
        if (y + 0.5 * d_max > y_top) break;
        const double x0 = -half_width + 0.5 * d_max + ((row % 2) ? 0.5 * spacing : 0.0);
        for (double x = x0; x + 0.5 * d_max <= half_width + 1e-12; x += spacing) sites.push_back({x, y});
    }
    return sites;
}

}  // namespace

Discs lattice_packing(const Scenario& s) {
    const std::vector<Vec2> sites = lattice_sites(s);
    const std::vector<std::uint8_t> types = shuffled_types(s.packing, sites.size(), s.run.seed);
    Discs discs;
    for (std::size_t k = 0; k < sites.size(); ++k)
        discs.add(sites[k], 0.5 * s.packing.diameters_m[types[k]], s.packing.masses_kg[types[k]], types[k]);
    return discs;
}

std::size_t remove_discs_in_tools(Discs& discs, const std::vector<Tool>& tools) {
    std::vector<bool> keep(discs.size(), true);
    std::size_t removed = 0;
    for (std::size_t k = 0; k < discs.size(); ++k) {
        keep[k] = std::none_of(tools.begin(), tools.end(), [&](const Tool& tool) {
            return tool_surface(tool, discs.position(k), discs.r_m[k]).has_value();
        });
        removed += keep[k] ? 0 : 1;
    }
    discs.keep_only(keep);
    return removed;
}

Discs initial_packing(const Scenario& s) {
    switch (s.packing.kind) {
        case PackingKind::grown: return grown_start(s);
        case PackingKind::lattice: return lattice_packing(s);
        case PackingKind::rows: return rows_packing(s);
        case PackingKind::file: return file_packing(s);
    }
    return {};
}

}  // namespace soilbin
