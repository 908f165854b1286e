#pragma once
// A finished run's viewer frames (frames.json and frames.bin, written by
// frames_file.hpp) read back: what `soilbin vtk` converts and what
// `soilbin compare --seeds` measures trajectories with.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bonds/failure_mode.hpp"
#include "geometry/vec2.hpp"

namespace soilbin {

class FramesReader {
public:
    // Throws std::invalid_argument where `results_dir` holds no frames, or
    // frames.bin is shorter than frames.json says.
    explicit FramesReader(const std::filesystem::path& results_dir);

    std::size_t frames() const { return frames_; }
    std::size_t discs() const { return discs_; }
    std::size_t bonds() const { return bonds_; }
    const std::vector<double>& times_s() const { return times_s_; }
    // The rest of frames.json: disc_radii_m, bond_ends, tools.
    const nlohmann::json& header() const { return header_; }

    // To the frames' quantum (0.05 mm for the paper's bin), in the bin's frame.
    Vec2 position_m(std::size_t frame, std::size_t disc) const;
    bonds::FailureMode bond_mode(std::size_t frame, std::size_t bond) const;
    Vec2 tool_offset_m(std::size_t frame, std::size_t tool) const;

private:
    template <class T>
    T read(std::size_t frame, std::size_t at) const;

    nlohmann::json header_;
    std::string bytes_;
    std::size_t frames_ = 0, discs_ = 0, bonds_ = 0, frame_bytes_ = 0;
    std::size_t tool_at_ = 0, position_at_ = 0, bond_at_ = 0;
    double quantum_m_ = 0.0;
    std::vector<double> times_s_;
};

}  // namespace soilbin
