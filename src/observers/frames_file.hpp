#pragma once
// Frames for the viewer (run.frames_every_s, docs/viewer.md): at the first
// step whose time reaches each multiple of the interval, the disc positions,
// the state of every bond and the tool offsets, packed compactly. Kept in
// memory (~78 kB a frame for the paper's bin) and written at the end of the
// run as frames.bin, then frames.json, each atomically.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "checkpoint/byte_archive.hpp"
#include "state/world.hpp"

namespace soilbin {

// Frame k is taken at k * every_s, k = 0 .. floor(duration_s / every_s).
std::size_t frame_count(double duration_s, double every_s);

// Positions are stored as int16 multiples of this quantum, relative to the
// bin's frame (x = 0 at its centre, y = 0 at the initial surface): 0.05 mm,
// or coarser for a bin so large that +-32767 quanta would not reach twice
// its half-width or depth.
double position_quantum_m(const BinSettings& bin);

class FramesRecorder {
public:
    // every_s = 0 records nothing. The world gives the counts and the radii.
    FramesRecorder(const Scenario& s, const World& world);
    // Call before the first step and after every step; a frame time counts as
    // reached within half a step, as snapshots do.
    void observe(const World& world, double dt_s);
    // frames.bin and frames.json under out_dir; nothing when every_s = 0.
    void write(const std::filesystem::path& out_dir) const;

    std::size_t taken() const { return times_s_.size(); }
    std::size_t frame_bytes() const { return frame_bytes_; }
    const std::string& bytes() const { return bytes_; }
    // The frames taken so far, for a checkpoint; restore on a recorder made from the same World.
    void save(ByteWriter& out) const;
    void restore(ByteReader& in);

private:
    const Scenario& scenario_;
    std::size_t wanted_ = 0;
    double quantum_m_ = 0.0;
    std::size_t discs_ = 0, bonds_ = 0, tools_ = 0;
    std::size_t frame_bytes_ = 0;
    std::vector<double> times_s_;
    std::vector<double> radii_m_;
    std::vector<std::int32_t> bond_ends_;  // i0, j0, i1, j1, ...
    std::string bytes_;                    // frames.bin so far
};

}  // namespace soilbin
