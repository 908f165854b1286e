#include "lab/specimen.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engines/engine.hpp"

namespace soilbin::lab {

namespace {

Box extent_of(const Discs& d) {
    Box e;
    e.lo = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    e.hi = -1.0 * e.lo;
    for (std::size_t k = 0; k < d.size(); ++k) {
        e.lo = {std::min(e.lo.x, d.x_m[k] - d.r_m[k]), std::min(e.lo.y, d.y_m[k] - d.r_m[k])};
        e.hi = {std::max(e.hi.x, d.x_m[k] + d.r_m[k]), std::max(e.hi.y, d.y_m[k] + d.r_m[k])};
    }
    return e;
}

}  // namespace

Specimen specimen_of(const Scenario& s, PreparedPacking prepared, std::string_view engine_name, Progress& progress,
                     bool release) {
    if (prepared.world.discs.size() == 0) throw std::runtime_error("the mould holds no discs: the specimen is empty");
    if (!release) {
        Specimen held;
        held.extent_m = {{-0.5 * s.bin.width_m, -s.bin.depth_m},
                         {0.5 * s.bin.width_m, extent_of(prepared.world.discs).hi.y}};
        held.prepared = std::move(prepared);
        return held;
    }
    const Scenario frame = loading_frame(s, extent_of(prepared.world.discs), {});
    // Coming to rest is part of preparing the specimen, and beds are prepared
    // on the DEM engines: the hybrid takes over for the test itself.
    const std::string_view releasing = engine_name == "box2d" ? "reference" : engine_name;
    std::unique_ptr<Engine> engine = make_engine(releasing, frame, std::move(prepared.world));
    StepControls freed = StepControls::of_run(frame);
    freed.global_damping_per_s = s.packing.settle_damping_per_s;
    engine->set_controls(freed);
    const double n = static_cast<double>(engine->world().discs.size());
    const auto max_steps = static_cast<std::int64_t>(std::ceil(std::max(s.packing.settle_s, 0.01) / s.run.dt_s));
    for (std::int64_t k = 1; k <= max_steps; ++k) {
        engine->step();
        if (k % 100 == 0 && kinetic_energy_J(engine->world().discs) / n < s.packing.settle_ke_per_disc_J) break;
        progress.update("out of the mould", k * s.run.dt_s, max_steps * s.run.dt_s, k, engine->world());
    }
    Specimen specimen;
    specimen.prepared.report = prepared.report;
    specimen.prepared.world = engine->take_world();
    World& w = specimen.prepared.world;
    for (std::size_t k = 0; k < w.discs.size(); ++k)
        w.discs.vx_m_per_s[k] = w.discs.vy_m_per_s[k] = w.discs.w_rad_per_s[k] = 0.0;
    w.time_s = 0.0;
    w.step = 0;
    specimen.extent_m = extent_of(w.discs);
    return specimen;
}

ToolSettings platen(std::string name, const Box& b, double friction_deg) {
    ToolSettings tool;
    tool.name = std::move(name);
    tool.friction_deg = friction_deg;
    tool.pieces.push_back({{b.lo, {b.hi.x, b.lo.y}, b.hi, {b.lo.x, b.hi.y}}});  // counter-clockwise
    return tool;
}

Scenario loading_frame(const Scenario& s, const Box& reach_m, std::vector<ToolSettings> platens) {
    Scenario frame = s;
    frame.run.gravity_m_per_s2 = 0.0;
    const Vec2 size = reach_m.hi - reach_m.lo;
    const double margin_m = std::max(size.x, size.y);
    frame.bin.width_m = 2.0 * (std::max(std::fabs(reach_m.lo.x), std::fabs(reach_m.hi.x)) + margin_m);
    frame.bin.depth_m = -reach_m.lo.y + margin_m;
    frame.tools = std::move(platens);
    return frame;
}

World loading_world(const Specimen& specimen, const Scenario& frame) {
    World world = specimen.prepared.world;
    world.tools = tools_at_start(frame);
    world.time_s = 0.0;
    world.step = 0;
    return world;
}

double face_height_m(const Discs& d, double x_lo_m, double x_hi_m, bool below) {
    double h = below ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < d.size(); ++k) {
        const double dx = std::max({0.0, x_lo_m - d.x_m[k], d.x_m[k] - x_hi_m});
        if (dx >= d.r_m[k]) continue;
        const double reach = std::sqrt(d.r_m[k] * d.r_m[k] - dx * dx);
        h = below ? std::min(h, d.y_m[k] - reach) : std::max(h, d.y_m[k] + reach);
    }
    return h;
}

}  // namespace soilbin::lab
