#pragma once
// Reading back what a run saved (docs/outputs.md), so that the pictures and
// plots are drawn from the files alone, without re-running the physics.
// Each reader throws std::runtime_error naming the file on a missing or
// malformed file.
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "bonds/failure_mode.hpp"
#include "geometry/vec2.hpp"

namespace soilbin::pictures {

// particles_*.csv: the disc centres and radii, in id order, and their
// velocities where the file has vx_m_per_s and vy_m_per_s (empty otherwise:
// a file written before they were saved, or one made by hand, still reads).
struct DiscPositions {
    std::vector<Vec2> centre_m;
    std::vector<double> r_m;
    std::vector<Vec2> velocity_m_per_s;  // empty, or one per disc
    std::size_t size() const { return centre_m.size(); }
    bool has_velocities() const { return !centre_m.empty() && velocity_m_per_s.size() == centre_m.size(); }
};
DiscPositions read_particles(const std::filesystem::path& file);

// bonds_final.csv.
struct SavedBond {
    std::size_t i = 0, j = 0;
    bonds::FailureMode mode = bonds::FailureMode::none;
    double failure_time_s = std::numeric_limits<double>::infinity();  // infinity while intact
};
std::vector<SavedBond> read_bonds(const std::filesystem::path& file);

// A bond is intact at time t if it was still intact at the end or failed after t.
inline bool intact_at(const SavedBond& b, double t_s) {
    return b.mode == bonds::FailureMode::none || b.failure_time_s > t_s;
}

// snapshots/index.json: one entry per snapshot, its particles file relative
// to the snapshots folder and the tool offsets by tool name.
struct SnapshotEntry {
    double time_s = 0.0;
    std::string file;
    std::vector<std::pair<std::string, Vec2>> tool_offsets_m;
};
std::vector<SnapshotEntry> read_snapshot_index(const std::filesystem::path& file);

// timeseries.csv: columns by header name, one value per row.
struct Timeseries {
    std::vector<std::string> names;
    std::vector<std::vector<double>> columns;  // columns[c][row]
    bool has(const std::string& name) const;
    const std::vector<double>& column(const std::string& name) const;  // throws if absent
};
Timeseries read_timeseries(const std::filesystem::path& file);

}  // namespace soilbin::pictures
