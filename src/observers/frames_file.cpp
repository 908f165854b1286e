#include "observers/frames_file.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "observers/atomic_file.hpp"

namespace soilbin {

static_assert(std::endian::native == std::endian::little, "frames.bin is little-endian; add byte swapping here");

namespace {

constexpr double kFinestQuantum_m = 5e-5;
constexpr double kInt16Reach = 32000.0;  // a little inside 32767, so that clamping is rare

template <typename T>
void append(std::string& out, T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    out.append(raw, sizeof(T));
}

std::int16_t quantised(double v_m, double quantum_m) {
    const double q = std::round(v_m / quantum_m);
    return static_cast<std::int16_t>(std::clamp(q, -32767.0, 32767.0));
}

}  // namespace

std::size_t frame_count(double duration_s, double every_s) {
    if (!(every_s > 0.0)) return 0;
    // The tolerance keeps 1.3 / 0.0065 (199.99999...) at 200 intervals.
    return static_cast<std::size_t>(std::floor(duration_s / every_s + 1e-9)) + 1;
}

double position_quantum_m(const BinSettings& bin) {
    const double reach_m = 2.0 * std::max(0.5 * bin.width_m, bin.depth_m);
    return std::max(kFinestQuantum_m, reach_m / kInt16Reach);
}

FramesRecorder::FramesRecorder(const Scenario& s, const World& world)
    : scenario_(s),
      wanted_(frame_count(s.run.duration_s, s.run.frames_every_s)),
      quantum_m_(position_quantum_m(s.bin)),
      discs_(world.discs.size()),
      bonds_(world.bonds.size()),
      tools_(world.tools.size()) {
    // Tool offsets first (float32), then positions (int16), then bond states
    // (uint8), the frame padded to 4 bytes: every typed view stays aligned.
    frame_bytes_ = (8 * tools_ + 4 * discs_ + bonds_ + 3) / 4 * 4;
    if (wanted_ == 0) return;
    radii_m_ = world.discs.r_m;
    bond_ends_.reserve(2 * bonds_);
    for (std::size_t b = 0; b < bonds_; ++b) {
        bond_ends_.push_back(world.bonds.first(static_cast<std::int32_t>(b)));
        bond_ends_.push_back(world.bonds.second(static_cast<std::int32_t>(b)));
    }
    bytes_.reserve(wanted_ * frame_bytes_);
}

void FramesRecorder::observe(const World& world, double dt_s) {
    while (times_s_.size() < wanted_ &&
           world.time_s >= static_cast<double>(times_s_.size()) * scenario_.run.frames_every_s - 0.5 * dt_s) {
        const std::size_t start = bytes_.size();
        for (const Tool& tool : world.tools) {
            append(bytes_, static_cast<float>(tool.offset_m.x));
            append(bytes_, static_cast<float>(tool.offset_m.y));
        }
        for (std::size_t k = 0; k < discs_; ++k) {
            append(bytes_, quantised(world.discs.x_m[k], quantum_m_));
            append(bytes_, quantised(world.discs.y_m[k], quantum_m_));
        }
        for (std::size_t b = 0; b < bonds_; ++b)
            bytes_.push_back(static_cast<char>(world.bonds.mode(static_cast<std::int32_t>(b))));
        bytes_.resize(start + frame_bytes_, '\0');
        times_s_.push_back(world.time_s);
    }
}

void FramesRecorder::write(const std::filesystem::path& out_dir) const {
    if (wanted_ == 0) return;
    nlohmann::json tools = nlohmann::json::array();
    for (const ToolSettings& tool : scenario_.tools) {
        nlohmann::json pieces = nlohmann::json::array();
        for (const ConvexPiece& piece : tool.pieces) {
            nlohmann::json vertices = nlohmann::json::array();
            for (const Vec2 v : piece.vertices_m) vertices.push_back({v.x, v.y});
            pieces.push_back(vertices);
        }
        tools.push_back({{"name", tool.name}, {"pieces_m", pieces}});
    }
    const std::size_t tool_offset = 0, position_offset = 8 * tools_, bond_offset = position_offset + 4 * discs_;
    const nlohmann::json header = {
        {"format", "soilbin-frames"},
        {"version", 1},
        {"scenario", scenario_.name},
        {"units", {{"length", "m"}, {"time", "s"}}},
        {"frames_every_s", scenario_.run.frames_every_s},
        {"frame_count", times_s_.size()},
        {"disc_count", discs_},
        {"bond_count", bonds_},
        {"tool_count", tools_},
        {"times_s", times_s_},
        {"bin", {{"width_m", scenario_.bin.width_m}, {"depth_m", scenario_.bin.depth_m}}},
        {"binary",
         {{"file", "frames.bin"},
          {"byte_order", "little"},
          {"frame_bytes", frame_bytes_},
          {"total_bytes", bytes_.size()},
          {"tool_offsets_m", {{"offset", tool_offset}, {"type", "float32"}, {"per_item", 2}}},
          {"positions", {{"offset", position_offset}, {"type", "int16"}, {"per_item", 2}, {"quantum_m", quantum_m_}}},
          {"bond_states", {{"offset", bond_offset}, {"type", "uint8"}, {"per_item", 1}}}}},
        {"bond_state_codes", {"intact", "tensile", "shear_compression", "shear_tension"}},
        {"disc_radii_m", radii_m_},
        {"bond_ends", bond_ends_},
        {"tools", tools},
    };
    // The binary first: a frames.json always describes a whole frames.bin.
    write_file_atomically(out_dir / "frames.bin", bytes_);
    write_file_atomically(out_dir / "frames.json", header.dump() + "\n");
}

void FramesRecorder::save(ByteWriter& out) const { out.put(times_s_), out.put(bytes_); }

void FramesRecorder::restore(ByteReader& in) { in.get(times_s_), in.get(bytes_); }

}  // namespace soilbin
