#pragma once
// Snapshots for the pictures (run.snapshots_s): at the first step whose time
// reaches each requested time, the disc positions (as particles_*.csv) and the
// tool offsets. Kept in memory and written with the other results at the end:
// snapshots/particles_<ms>ms.csv and snapshots/index.json (docs/outputs.md).
// Bond states need no snapshot: a bond is intact at t if it is intact at the
// end or failed after t (bonds_final.csv).
#include <filesystem>
#include <string>
#include <vector>

#include "checkpoint/byte_archive.hpp"
#include "geometry/vec2.hpp"
#include "state/world.hpp"

namespace soilbin {

// "particles_00650ms.csv" for 0.65 s: the time rounded to the millisecond.
std::string snapshot_file_name(double time_s);

class SnapshotRecorder {
public:
    explicit SnapshotRecorder(std::vector<double> requested_times_s) : requested_s_(std::move(requested_times_s)) {}
    // Call before the first step and after every step. A time counts as
    // reached within half a step, so that rounding in time_s never delays a
    // snapshot by a whole step.
    void observe(const World& world, double dt_s);
    // Writes snapshots/ under out_dir, each file atomically.
    void write(const std::filesystem::path& out_dir) const;
    std::size_t taken() const { return taken_.size(); }
    // The snapshots taken so far, for a checkpoint.
    void save(ByteWriter& out) const;
    void restore(ByteReader& in);

private:
    struct Taken {
        double requested_s = 0.0;
        double time_s = 0.0;
        std::string particles_csv;
        std::vector<std::pair<std::string, Vec2>> tool_offsets_m;
    };
    std::vector<double> requested_s_;
    std::vector<Taken> taken_;
};

}  // namespace soilbin
