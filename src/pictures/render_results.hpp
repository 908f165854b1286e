#pragma once
// `soilbin render`: every picture and plot of a results folder, from its
// saved files alone (docs/pictures.md):
//   pictures/snapshot_<ms>ms.png  one per snapshot (snapshots/index.json)
//   pictures/strip.png            the snapshots one under the other (the paper's Fig. 14)
//   pictures/final.png            the end of the run
//   plots/bonds_broken.png, tool_forces.png, kinetic_energy.png, surface_profile.png, bond_rose.png
// Each is written whole (image_file.hpp). `soilbin run` calls it at the end.
#include <filesystem>
#include <vector>

#include "pictures/bin_picture.hpp"
#include "pictures/pixel_map.hpp"
#include "pictures/saved_run.hpp"

namespace soilbin::pictures {

struct RenderOptions {
    bool svg = false, pdf = false;  // also write each picture and plot as SVG, PDF
    bool colour_modes = false;
    bool colour_displacement = false;
    bool colour_speed = false;   // discs by speed; needs the velocity columns in the particle files
    bool failure_zones = false;  // each tool's failure zone and plane in the final picture
};

// Renders what is in `results_dir`; returns the files written. Throws
// std::runtime_error (a missing or malformed file) or ScenarioError (its
// scenario.toml no longer loads).
std::vector<std::filesystem::path> render_results(const std::filesystem::path& results_dir,
                                                  const RenderOptions& options);

// The picture options of `options` for `run` (its displacement colour scale).
PictureOptions picture_options(const RenderOptions& options, const SavedRun& run);

// The displacement at the top of the colour scale: the 99th percentile of the
// discs' displacements, rounded up to 1, 2 or 5 times a power of ten.
double displacement_full_scale_m(const DiscPositions& initial, const DiscPositions& final_discs);

// The speed at the top of the colour scale: the 99th percentile of the discs'
// speeds over all the drawn states (the end alone is mostly at rest), rounded
// up likewise. Throws std::runtime_error if a state has no velocities.
double speed_full_scale_m_per_s(const SavedRun& run);

}  // namespace soilbin::pictures
