#include "compare/rebound.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace soilbin {

double rebound_restitution(const Scenario& scenario, const std::string& engine_name,
                           const EngineFactory& box2d_factory) {
    Scenario s = scenario;
    s.tools.clear();
    s.bin.depth_m = 0.02;  // the disc near Box2D's origin (the bin's mid-depth), as in the micro cases
    s.run.gravity_m_per_s2 = 0.0;
    s.run.global_damping_per_s = 0.0;
    const auto& d = s.packing.diameters_m;
    if (d.empty() || s.packing.masses_kg.size() != d.size())
        throw std::invalid_argument("rebound: the scenario names no element types");
    const auto type = static_cast<std::size_t>(std::min_element(d.begin(), d.end()) - d.begin());
    const double r_m = 0.5 * d[type];
    World w;
    w.discs.add({0.0, -s.bin.depth_m + r_m + 1e-5}, r_m, s.packing.masses_kg[type], static_cast<std::uint8_t>(type));
    w.discs.vy_m_per_s[0] = -kReboundSpeed_m_per_s;
    const std::unique_ptr<Engine> engine = engine_name == "box2d" ? box2d_engine_for(s, std::move(w), box2d_factory)
                                                                  : make_engine(engine_name, s, std::move(w));
    // Long after the contact (about 18 steps at Table 2's dt) is over.
    const auto steps = static_cast<std::int64_t>(std::ceil(0.02 / s.run.dt_s));
    for (std::int64_t k = 0; k < steps; ++k) engine->step();
    return engine->world().discs.vy_m_per_s[0] / kReboundSpeed_m_per_s;
}

}  // namespace soilbin
