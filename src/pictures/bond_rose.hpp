#pragma once
// Rose diagrams of bond orientations (docs/pictures.md): polar histograms of
// the bonds' directions at t = 0, one rose for all the bonds and one for the
// broken bonds of each failure mode, side by side in plots/bond_rose.png.
// A bond has no sense, so the directions are binned over [0, 180) and each
// bin drawn twice, at theta and theta + 180.
#include <filesystem>
#include <string>
#include <vector>

#include <cairo.h>

#include "pictures/colours.hpp"
#include "pictures/image_file.hpp"
#include "pictures/plot.hpp"
#include "pictures/results_files.hpp"

namespace soilbin::pictures {

inline constexpr int kRoseBins = 36;  // 5 degrees each over [0, 180)

// Bin k counts the directions in [(k - 1/2) w, (k + 1/2) w), w = 180 / bins
// degrees, each direction taken modulo 180 first: the bins are centred on
// the multiples of w, so that a lattice's 0, 60 and 120 degrees each fall in
// the middle of one bin rather than on the edge between two.
std::vector<std::size_t> rose_counts(const std::vector<double>& directions_deg, int bins = kRoseBins);

struct Rose {
    std::string label;
    Rgb colour;
    std::vector<std::size_t> counts;  // kRoseBins
    std::size_t total = 0;
};

// All the bonds, then the broken ones by mode (tensile, shear under
// compression, shear under tension), each at its discs' positions in `initial`.
std::vector<Rose> bond_roses(const DiscPositions& initial, const std::vector<SavedBond>& bonds);

// Where a rose sits in its panel: its centre and the radius of its largest bin, in pixels.
struct RoseFrame {
    double cx = 0, cy = 0, radius = 0;
};
RoseFrame rose_frame(Rect area);

// One rose in `area`: its label and count on top, the wedges scaled to its
// own largest bin, the isotropic level (total / bins) dashed.
void draw_rose(cairo_t* cr, Rect area, const Rose& rose);

// plots/bond_rose in `format`, the roses of bond_roses side by side.
std::filesystem::path write_bond_rose(const std::filesystem::path& folder, ImageFormat format,
                                      const DiscPositions& initial, const std::vector<SavedBond>& bonds);

}  // namespace soilbin::pictures
