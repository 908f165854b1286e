#include "observers/timeseries_csv.hpp"

#include <algorithm>

namespace soilbin {

TimeseriesRecorder::TimeseriesRecorder(const World& world) {
    text_.field(std::string("time_s")).field(std::string("bonds_intact")).field(std::string("broken_tensile"));
    text_.field(std::string("broken_shear_compression")).field(std::string("broken_shear_tension"));
    text_.field(std::string("touching_pairs"))
        .field(std::string("tool_contacts"))
        .field(std::string("kinetic_energy_J"));
    for (const Tool& tool : world.tools) {
        const std::string& n = tool.settings.name;
        text_.field(n + "_fx_N").field(n + "_fy_N").field(n + "_moment_Nm").field(n + "_offset_y_m");
    }
    for (std::size_t k = 0; k < world.discs.size() && watched_discs_.size() < kMaxWatchedDiscs; ++k) {
        if (!world.discs.prescribed[k]) continue;
        watched_discs_.push_back(k);
        const std::string n = "disc" + std::to_string(k);
        text_.field(n + "_fx_N").field(n + "_fy_N").field(n + "_torque_Nm");
    }
    text_.end_row();
}

void TimeseriesRecorder::sample(const World& w) {
    using bonds::FailureMode;
    const double ke = kinetic_energy_J(w.discs);
    peak_ke_J_ = std::max(peak_ke_J_, ke);
    last_ke_J_ = ke;
    times_s_.push_back(w.time_s);
    ke_J_.push_back(ke);
    text_.field(w.time_s)
        .field(static_cast<unsigned long long>(w.bonds.intact_count()))
        .field(static_cast<unsigned long long>(w.bonds.broken_count(FailureMode::tensile)))
        .field(static_cast<unsigned long long>(w.bonds.broken_count(FailureMode::shear_compression)))
        .field(static_cast<unsigned long long>(w.bonds.broken_count(FailureMode::shear_tension)))
        .field(static_cast<unsigned long long>(w.touching_pairs))
        .field(static_cast<unsigned long long>(w.tool_contacts))
        .field(ke);
    for (const Tool& tool : w.tools)
        text_.field(tool.force_N.x).field(tool.force_N.y).field(tool.moment_Nm).field(tool.offset_m.y);
    // The net load of the last step on a prescribed disc: contacts, bonds, gravity.
    for (const std::size_t k : watched_discs_)
        text_.field(w.discs.fx_N[k]).field(w.discs.fy_N[k]).field(w.discs.torque_Nm[k]);
    text_.end_row();
    ++rows_;
}

void TimeseriesRecorder::save(ByteWriter& out) const {
    out.put(times_s_), out.put(ke_J_), out.put(text_.str());
    out.put(static_cast<std::uint64_t>(rows_)), out.put(peak_ke_J_), out.put(last_ke_J_);
}

void TimeseriesRecorder::restore(ByteReader& in) {
    in.get(times_s_), in.get(ke_J_);
    text_.assign_rows(in.get<std::string>());
    rows_ = in.get<std::uint64_t>();
    in.get(peak_ke_J_), in.get(last_ke_J_);
}

}  // namespace soilbin
