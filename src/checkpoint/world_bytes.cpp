#include "checkpoint/world_bytes.hpp"

#include <stdexcept>
#include <string>

namespace soilbin {

void put_world_state(ByteWriter& out, const World& w) {
    w.discs.for_each_array([&](const auto& v) { out.put(v); });
    const bonds::BondTable& b = w.bonds;
    std::vector<std::int32_t> i(b.size()), j(b.size());
    std::vector<std::uint8_t> mode(b.size());
    std::vector<double> failure_time_s(b.size()), spring_N(b.size());
    for (std::size_t k = 0; k < b.size(); ++k) {
        const auto bond = static_cast<std::int32_t>(k);
        i[k] = b.first(bond), j[k] = b.second(bond);
        mode[k] = static_cast<std::uint8_t>(b.mode(bond));
        failure_time_s[k] = b.failure_time_s(bond), spring_N[k] = b.shear_spring_N(bond);
    }
    for (const auto* v : {&i, &j}) out.put(*v);
    out.put(mode);
    for (const auto* v : {&failure_time_s, &spring_N}) out.put(*v);
    out.put(w.time_s), out.put(w.step);
    out.put(static_cast<std::uint64_t>(w.touching_pairs)), out.put(static_cast<std::uint64_t>(w.tool_contacts));
}

World get_world_state(ByteReader& in) {
    World w;
    std::size_t discs = 0;
    bool first = true;
    w.discs.for_each_array([&](auto& v) {
        in.get(v);
        if (!first && v.size() != discs)
            throw std::invalid_argument(in.source() + ": the discs' arrays differ in length");
        discs = v.size(), first = false;
    });
    std::vector<std::int32_t> i, j;
    std::vector<std::uint8_t> mode;
    std::vector<double> failure_time_s, spring_N;
    in.get(i), in.get(j), in.get(mode), in.get(failure_time_s), in.get(spring_N);
    const std::size_t bonds = i.size();
    if (j.size() != bonds || mode.size() != bonds || failure_time_s.size() != bonds || spring_N.size() != bonds)
        throw std::invalid_argument(in.source() + ": the bonds' arrays differ in length");
    for (std::size_t k = 0; k < bonds; ++k) {
        if (i[k] < 0 || j[k] <= i[k] || static_cast<std::size_t>(j[k]) >= discs || mode[k] >= bonds::kFailureModeCount)
            throw std::invalid_argument(in.source() + ": bond " + std::to_string(k) + " is not a bond of these discs");
        const std::int32_t bond = w.bonds.install(i[k], j[k], spring_N[k]);
        if (const auto m = static_cast<bonds::FailureMode>(mode[k]); m != bonds::FailureMode::none)
            w.bonds.record_failure(bond, m, failure_time_s[k]);
    }
    in.get(w.time_s), in.get(w.step);
    w.touching_pairs = in.get<std::uint64_t>();
    w.tool_contacts = in.get<std::uint64_t>();
    return w;
}

void put_tools_state(ByteWriter& out, const std::vector<Tool>& tools) {
    out.put(static_cast<std::uint64_t>(tools.size()));
    for (const Tool& t : tools) {
        out.put(t.offset_m), out.put(t.velocity_m_per_s), out.put(t.force_N), out.put(t.moment_Nm);
        out.put(t.peak_force_N), out.put(t.peak_abs_force_N), out.put(t.work_on_soil_J);
    }
}

void get_tools_state(ByteReader& in, std::vector<Tool>& tools) {
    if (in.get<std::uint64_t>() != tools.size())
        throw std::invalid_argument(in.source() + ": other tools than the scenario's");
    for (Tool& t : tools) {
        in.get(t.offset_m), in.get(t.velocity_m_per_s), in.get(t.force_N), in.get(t.moment_Nm);
        in.get(t.peak_force_N), in.get(t.peak_abs_force_N), in.get(t.work_on_soil_J);
    }
}

}  // namespace soilbin
