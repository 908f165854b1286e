#include "state/world.hpp"

#include "geometry/convex_polygon.hpp"
#include "motion/motion.hpp"

namespace soilbin {

void Discs::add(Vec2 p, double r, double m, std::uint8_t type_index) {
    x_m.push_back(p.x);
    y_m.push_back(p.y);
    vx_m_per_s.push_back(0.0);
    vy_m_per_s.push_back(0.0);
    w_rad_per_s.push_back(0.0);
    angle_rad.push_back(0.0);
    r_m.push_back(r);
    m_kg.push_back(m);
    inertia_kgm2.push_back(0.5 * m * r * r);
    type.push_back(type_index);
    prescribed.push_back(0);
    fx_N.push_back(0.0);
    fy_N.push_back(0.0);
    torque_Nm.push_back(0.0);
}

namespace {
template <typename T>
void compact(std::vector<T>& values, const std::vector<bool>& keep) {
    std::size_t out = 0;
    for (std::size_t k = 0; k < values.size(); ++k)
        if (keep[k]) values[out++] = values[k];
    values.resize(out);
}
template <typename T>
void permute(std::vector<T>& values, const std::vector<std::size_t>& order) {
    std::vector<T> out(values.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[k] = values[order[k]];
    values.swap(out);
}
}  // namespace

void Discs::keep_only(const std::vector<bool>& keep) {
    for_each_array([&](auto& values) { compact(values, keep); });
}

void Discs::reorder(const std::vector<std::size_t>& order) {
    for_each_array([&](auto& values) { permute(values, order); });
}

double kinetic_energy_J(const Discs& d) {
    double e = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k) {
        e += 0.5 * d.m_kg[k] * (d.vx_m_per_s[k] * d.vx_m_per_s[k] + d.vy_m_per_s[k] * d.vy_m_per_s[k]);
        e += 0.5 * d.inertia_kgm2[k] * d.w_rad_per_s[k] * d.w_rad_per_s[k];
    }
    return e;
}

std::vector<Tool> tools_at_start(const Scenario& scenario) {
    std::vector<Tool> tools;
    for (const ToolSettings& s : scenario.tools) {
        Tool tool;
        tool.settings = s;
        for (const ConvexPiece& piece : s.pieces) tool.piece_boxes_m.push_back(bounding_box(piece.vertices_m));
        tool.offset_m = motion_offset_m(s.motion, 0.0);
        tools.push_back(tool);
    }
    return tools;
}

}  // namespace soilbin
