#pragma once
// One picture of the bin at one time, in the style of the paper's Figs. 9,
// 13 and 14: every intact bond a thin line between the two discs' centres
// (broken bonds left out, or coloured by failure mode), the tools solid at
// their offset, the initial surface y = 0 dashed, a scale bar in cm and the
// time in the top-left corner. Cracks show as the white gaps between bonds.
#include <utility>
#include <vector>

#include <cairo.h>

#include "pictures/pixel_map.hpp"
#include "pictures/results_files.hpp"
#include "scenario/scenario.hpp"

namespace soilbin::pictures {

struct BinState {
    double time_s = 0.0;
    const DiscPositions* discs = nullptr;  // positions at time_s, same ids as the bonds
    std::vector<Vec2> tool_offsets_m;      // one per scenario tool
};

// A tool's failure zone as drawn (docs/metrics.md): the cell edges between
// the zone and the rest, and the fitted failure plane from the tip toward the surface.
struct ZoneOutline {
    std::vector<std::pair<Vec2, Vec2>> edges_m;
    bool has_plane = false;
    Vec2 plane_from_m{}, plane_to_m{};  // at the tip's height, at the top of the fitted points
};

struct PictureOptions {
    bool colour_modes = false;                // broken bonds drawn, coloured by failure mode, with a legend
    bool colour_displacement = false;         // discs filled by their displacement from particles_initial.csv
    double displacement_full_scale_m = 0.05;  // the displacement at the top of the colour scale
    bool colour_speed = false;                // discs filled by their speed |v| (the state's vx_m_per_s, vy_m_per_s)
    double speed_full_scale_m_per_s = 0.1;    // the speed at the top of the colour scale
    std::vector<ZoneOutline> zones;           // drawn over the bonds, one colour per tool (zone_colour)
};

// Draws onto `cr` in the pixels of `map` (0..width_px, 0..height_px).
void draw_bin_picture(cairo_t* cr, const PixelMap& map, const Scenario& scenario, const BinState& state,
                      const DiscPositions& initial, const std::vector<SavedBond>& bonds, const PictureOptions& options);

// Length of the scale bar: 1, 2 or 5 times a power of ten centimetres, about a tenth of the bin.
double scale_bar_length_m(double bin_width_m);

}  // namespace soilbin::pictures
