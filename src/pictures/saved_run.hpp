#pragma once
// A results folder read back for drawing: its scenario, the particles at
// bonding, the bonds, and the states to draw (each snapshot, then the end),
// with the one frame all its pictures share.
#include <filesystem>
#include <string>
#include <vector>

#include "pictures/bin_picture.hpp"
#include "pictures/pixel_map.hpp"
#include "pictures/results_files.hpp"
#include "scenario/scenario.hpp"

namespace soilbin::pictures {

struct DrawnState {
    BinState bin;      // bin.discs points at discs
    std::string stem;  // picture file name without extension: snapshot_00250ms, final
    DiscPositions discs;
};

struct SavedRun {
    Scenario scenario;
    DiscPositions initial;
    std::vector<SavedBond> bonds;
    Timeseries timeseries;
    std::vector<DrawnState> states;  // the snapshots in time order, then the final state (always last)
    PixelMap map;
    SavedRun() = default;
    SavedRun(const SavedRun&) = delete;  // states point into themselves
    SavedRun& operator=(const SavedRun&) = delete;
    SavedRun(SavedRun&&) = default;  // the vector's buffer moves, the pointers stay valid
    const DrawnState& final_state() const { return states.back(); }
    std::size_t snapshot_count() const { return states.size() - 1; }
};

// Throws std::runtime_error naming a missing or malformed file, or
// ScenarioError when scenario.toml no longer loads.
SavedRun read_saved_run(const std::filesystem::path& results_dir);

// The frame every picture of a run shares: the bin 2000 px wide, from below
// the floor to above the highest disc or tool vertex in any of the states,
// with a band on top for the time, the legends and the scale bar.
PixelMap picture_map(const BinSettings& bin, double highest_m);

}  // namespace soilbin::pictures
