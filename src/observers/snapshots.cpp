#include "observers/snapshots.hpp"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "observers/atomic_file.hpp"
#include "observers/final_state_csv.hpp"

namespace soilbin {

std::string snapshot_file_name(double time_s) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "particles_%05lldms.csv", static_cast<long long>(std::llround(time_s * 1e3)));
    return buffer;
}

void SnapshotRecorder::observe(const World& world, double dt_s) {
    while (taken_.size() < requested_s_.size() && world.time_s >= requested_s_[taken_.size()] - 0.5 * dt_s) {
        Taken t;
        t.requested_s = requested_s_[taken_.size()];
        t.time_s = world.time_s;
        t.particles_csv = particles_csv(world.discs);
        for (const Tool& tool : world.tools) t.tool_offsets_m.emplace_back(tool.settings.name, tool.offset_m);
        taken_.push_back(std::move(t));
    }
}

void SnapshotRecorder::write(const std::filesystem::path& out_dir) const {
    const std::filesystem::path folder = out_dir / "snapshots";
    std::filesystem::create_directories(folder);
    nlohmann::json list = nlohmann::json::array();
    for (const Taken& t : taken_) {
        // Named by the requested time, which the scenario keeps 1 ms apart.
        const std::string file = snapshot_file_name(t.requested_s);
        write_file_atomically(folder / file, t.particles_csv);
        nlohmann::json tools = nlohmann::json::array();
        for (const auto& [name, offset] : t.tool_offsets_m)
            tools.push_back({{"name", name}, {"offset_m", {offset.x, offset.y}}});
        list.push_back({{"time_s", t.time_s}, {"requested_time_s", t.requested_s}, {"file", file}, {"tools", tools}});
    }
    write_file_atomically(folder / "index.json", nlohmann::json{{"snapshots", list}}.dump(2) + "\n");
}

void SnapshotRecorder::save(ByteWriter& out) const {
    out.put(static_cast<std::uint64_t>(taken_.size()));
    for (const Taken& t : taken_) {
        out.put(t.requested_s), out.put(t.time_s), out.put(t.particles_csv);
        out.put(static_cast<std::uint64_t>(t.tool_offsets_m.size()));
        for (const auto& [name, offset] : t.tool_offsets_m) out.put(name), out.put(offset);
    }
}

void SnapshotRecorder::restore(ByteReader& in) {
    taken_.resize(in.get<std::uint64_t>());
    for (Taken& t : taken_) {
        in.get(t.requested_s), in.get(t.time_s), in.get(t.particles_csv);
        t.tool_offsets_m.resize(in.get<std::uint64_t>());
        for (auto& [name, offset] : t.tool_offsets_m) in.get(name), in.get(offset);
    }
}

}  // namespace soilbin
