#pragma once
// The plots of a run, from timeseries.csv, the particle files and
// bonds_final.csv: bonds broken by mode, each tool's vertical and horizontal
// force, the kinetic energy, the final surface profile against the initial
// one, and the roses of the bonds' orientations (bond_rose.hpp).
#include <filesystem>
#include <vector>

#include "pictures/image_file.hpp"
#include "pictures/plot.hpp"
#include "pictures/results_files.hpp"
#include "pictures/surface_profile.hpp"
#include "scenario/scenario.hpp"

namespace soilbin::pictures {

PlotSpec bonds_broken_plot(const Timeseries& timeseries);
// The soil's force on each tool: its vertical (fy) or horizontal (fx) component.
PlotSpec tool_force_plot(const Timeseries& timeseries, const Scenario& scenario, bool vertical);
PlotSpec kinetic_energy_plot(const Timeseries& timeseries);
// The net force (both components) or torque on each prescribed disc that
// timeseries.csv holds (columns disc<k>_fx_N, _fy_N, _torque_Nm); empty when none.
PlotSpec prescribed_disc_plot(const Timeseries& timeseries, bool torque);
PlotSpec surface_profile_plot(const SurfaceProfile& initial, const SurfaceProfile& final_profile);

// Writes bonds_broken, tool_forces (with tools), prescribed_discs (with
// prescribed discs), kinetic_energy, surface_profile and bond_rose into
// `folder` in `format`; returns the paths written.
std::vector<std::filesystem::path> write_run_plots(const std::filesystem::path& folder, ImageFormat format,
                                                   const Scenario& scenario, const Timeseries& timeseries,
                                                   const DiscPositions& initial, const DiscPositions& final_discs,
                                                   const std::vector<SavedBond>& bonds);

}  // namespace soilbin::pictures
