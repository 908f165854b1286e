#pragma once
// VTK files for ParaView (run.vtk_every_s, docs/outputs.md): at each
// multiple of the interval, three XML PolyData files under vtk/ (binary
// appended data, raw, little-endian), and at the end one .pvd collection of
// each with the frames' times:
//   discs_NNNNN.vtp  the discs as points (a vertex each): radius_m, type,
//                    velocity_m_per_s, spin_rad_per_s, displacement_m (since
//                    t = 0), broken_bonds (per disc)
//   bonds_NNNNN.vtp  every bond as a line between its discs: state (0 intact,
//                    1 broken), failure_mode (bonds/failure_mode.hpp),
//                    failure_time_s (-1 while intact)
//   tools_NNNNN.vtp  each tool's convex pieces as polygons at its pose: tool
// Coordinates in metres, z = 0. Each file is written whole
// (atomic_file.hpp) as its frame is reached, so a long run's frames are on
// disk as it goes.
#include <filesystem>
#include <string>
#include <vector>

#include "checkpoint/byte_archive.hpp"
#include "scenario/scenario.hpp"
#include "state/world.hpp"

namespace soilbin {

class VtkRecorder {
public:
    // Records nothing where run.vtk_every_s is 0. `start` gives the positions displacements are measured from.
    VtkRecorder(const Scenario& scenario, const World& start, std::filesystem::path out_dir);
    // Call before the first step and after every step; a frame time counts as
    // reached within half a step.
    void observe(const World& world, double dt_s);
    // discs.pvd, bonds.pvd and tools.pvd; nothing where no frame was taken.
    void finish() const;

    std::size_t taken() const { return times_s_.size(); }
    // The frames written so far (their files are on disk), for a checkpoint.
    void save(ByteWriter& out) const { out.put(times_s_); }
    void restore(ByteReader& in) { in.get(times_s_); }

private:
    const Scenario& scenario_;
    std::filesystem::path out_dir_;
    std::size_t wanted_ = 0;
    std::vector<double> x0_m_, y0_m_;
    std::vector<double> times_s_;
};

// `soilbin vtk RESULTS_DIR`: a finished run's viewer frames (frames.bin,
// frames.json) as VTK files, as run.vtk_every_s would have written them at
// the frames' interval, from what the frames hold: positions to their
// quantum (0.05 mm), velocities as the difference between frames (spins 0),
// failure times to the frame. Returns the frames written; throws
// std::invalid_argument where the folder holds no frames.
std::size_t frames_to_vtk(const std::filesystem::path& results_dir);

// The three collections (discs.pvd, bonds.pvd, tools.pvd) of frames at these times, under out_dir.
void write_vtk_collections(const std::filesystem::path& out_dir, const std::vector<double>& times_s);

// The three files of one frame, numbered `index`, under `folder`.
void write_vtk_frame(const std::filesystem::path& folder, std::size_t index, const World& world,
                     const std::vector<double>& x0_m, const std::vector<double>& y0_m);

}  // namespace soilbin
