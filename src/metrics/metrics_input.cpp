#include "metrics/metrics_input.hpp"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "motion/motion.hpp"
#include "scenario/load_scenario.hpp"

namespace soilbin::metrics {

std::vector<ToolAtStart> tools_at_start_pose(const Scenario& scenario) {
    std::vector<ToolAtStart> tools;
    for (const ToolSettings& s : scenario.tools) {
        ToolAtStart t;
        t.name = s.name;
        t.motion = s.motion;
        const Vec2 offset = motion_offset_m(s.motion, 0.0);
        for (const ConvexPiece& piece : s.pieces) {
            std::vector<Vec2> moved;
            for (Vec2 v : piece.vertices_m) moved.push_back(v + offset);
            t.pieces_m.push_back(std::move(moved));
        }
        tools.push_back(std::move(t));
    }
    return tools;
}

pictures::DiscPositions disc_positions(const Discs& discs) {
    pictures::DiscPositions p;
    for (std::size_t k = 0; k < discs.size(); ++k) {
        p.centre_m.push_back(discs.position(k));
        p.r_m.push_back(discs.r_m[k]);
    }
    return p;
}

MetricsInput metrics_input(const Scenario& scenario, const pictures::DiscPositions& initial, const World& world) {
    MetricsInput in;
    in.bin_width_m = scenario.bin.width_m;
    in.initial = initial;
    in.final = disc_positions(world.discs);
    for (std::size_t b = 0; b < world.bonds.size(); ++b) {
        const auto k = static_cast<std::int32_t>(b);
        pictures::SavedBond saved;
        saved.i = static_cast<std::size_t>(world.bonds.first(k));
        saved.j = static_cast<std::size_t>(world.bonds.second(k));
        saved.mode = world.bonds.mode(k);
        if (!world.bonds.intact(k)) saved.failure_time_s = world.bonds.failure_time_s(k);
        in.bonds.push_back(saved);
    }
    in.tools = tools_at_start_pose(scenario);
    for (std::size_t t = 0; t < in.tools.size() && t < world.tools.size(); ++t)
        in.tools[t].work_J = world.tools[t].work_on_soil_J;
    in.simulated_time_s = world.time_s;
    return in;
}

MetricsInput metrics_input(const std::filesystem::path& dir) {
    const Scenario scenario = load_scenario(dir / "scenario.toml");
    MetricsInput in;
    in.bin_width_m = scenario.bin.width_m;
    in.initial = pictures::read_particles(dir / "particles_initial.csv");
    in.final = pictures::read_particles(dir / "particles_final.csv");
    in.bonds = pictures::read_bonds(dir / "bonds_final.csv");
    in.tools = tools_at_start_pose(scenario);
    std::ifstream file(dir / "summary.json");
    if (!file) throw std::runtime_error("cannot read " + (dir / "summary.json").string());
    const nlohmann::json summary = nlohmann::json::parse(file);
    in.simulated_time_s = summary.at("simulated_time_s").get<double>();
    const auto& tools = summary.at("tools");
    for (std::size_t t = 0; t < in.tools.size() && t < tools.size(); ++t)
        in.tools[t].work_J = tools[t].at("work_on_soil_J").get<double>();
    return in;
}

}  // namespace soilbin::metrics
