#include "observers/frames_reader.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace soilbin {

FramesReader::FramesReader(const std::filesystem::path& dir) {
    std::ifstream header_in(dir / "frames.json");
    std::ifstream bytes_in(dir / "frames.bin", std::ios::binary);
    if (!header_in || !bytes_in)
        throw std::invalid_argument(dir.string() +
                                    ": no frames.json and frames.bin (run it with run.frames_every_s > 0, "
                                    "or set run.vtk_every_s to write VTK as it runs)");
    header_ = nlohmann::json::parse(header_in);
    bytes_.assign(std::istreambuf_iterator<char>(bytes_in), std::istreambuf_iterator<char>());
    frames_ = header_["frame_count"];
    discs_ = header_["disc_count"];
    bonds_ = header_["bond_count"];
    const nlohmann::json& binary = header_["binary"];
    frame_bytes_ = binary["frame_bytes"];
    if (bytes_.size() < frames_ * frame_bytes_)
        throw std::invalid_argument(dir.string() + ": frames.bin is shorter than frames.json says");
    tool_at_ = binary["tool_offsets_m"]["offset"];
    position_at_ = binary["positions"]["offset"];
    bond_at_ = binary["bond_states"]["offset"];
    quantum_m_ = binary["positions"]["quantum_m"];
    times_s_ = header_["times_s"].get<std::vector<double>>();
    times_s_.resize(frames_);
}

template <class T>
T FramesReader::read(std::size_t frame, std::size_t at) const {
    T value;
    std::memcpy(&value, bytes_.data() + frame * frame_bytes_ + at, sizeof value);
    return value;
}

Vec2 FramesReader::position_m(std::size_t frame, std::size_t disc) const {
    return {quantum_m_ * read<std::int16_t>(frame, position_at_ + 4 * disc),
            quantum_m_ * read<std::int16_t>(frame, position_at_ + 4 * disc + 2)};
}

bonds::FailureMode FramesReader::bond_mode(std::size_t frame, std::size_t bond) const {
    return static_cast<bonds::FailureMode>(read<std::uint8_t>(frame, bond_at_ + bond));
}

Vec2 FramesReader::tool_offset_m(std::size_t frame, std::size_t tool) const {
    return {read<float>(frame, tool_at_ + 8 * tool), read<float>(frame, tool_at_ + 8 * tool + 4)};
}

}  // namespace soilbin
