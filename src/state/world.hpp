#pragma once
// The shared state both engines step: discs (structure of arrays), the bond
// table, and the tools with what they felt. Observers read it; only engines
// (and packing preparation) write it.
#include <cstdint>
#include <string>
#include <vector>

#include "bonds/bond_table.hpp"
#include "geometry/box.hpp"
#include "geometry/vec2.hpp"
#include "scenario/scenario.hpp"

namespace soilbin {

struct Discs {
    std::vector<double> x_m, y_m;
    std::vector<double> vx_m_per_s, vy_m_per_s;
    std::vector<double> w_rad_per_s, angle_rad;
    std::vector<double> r_m, m_kg, inertia_kgm2;  // I = m r^2 / 2 (solid disc)
    std::vector<std::uint8_t> type;               // index into packing.diameters_m
    // Prescribed discs keep their velocity whatever the forces (micro tests).
    std::vector<std::uint8_t> prescribed;
    // Net force and torque (contacts, bonds, gravity, damping) of the last
    // step that kept them (every step unless Engine::keep_disc_loads says not).
    std::vector<double> fx_N, fy_N, torque_Nm;

    // Calls each(v) for every per-disc array v above, in the order they are declared.
    template <class Each>
    void for_each_array(Each each) {
        for (auto* v : {&x_m, &y_m, &vx_m_per_s, &vy_m_per_s, &w_rad_per_s, &angle_rad, &r_m, &m_kg, &inertia_kgm2})
            each(*v);
        each(type);
        each(prescribed);
        for (auto* v : {&fx_N, &fy_N, &torque_Nm}) each(*v);
    }
    template <class Each>
    void for_each_array(Each each) const {
        const_cast<Discs*>(this)->for_each_array([&](const auto& v) { each(v); });
    }

    std::size_t size() const { return x_m.size(); }
    void add(Vec2 position_m, double radius_m, double mass_kg, std::uint8_t type_index);
    // Removes the discs whose keep[k] is false, preserving the order of the rest.
    void keep_only(const std::vector<bool>& keep);
    // Numbers the discs afresh: disc k becomes the one that was disc order[k]
    // (order: a permutation of 0 .. size() - 1).
    void reorder(const std::vector<std::size_t>& order);
    Vec2 position(std::size_t k) const { return {x_m[k], y_m[k]}; }
    Vec2 velocity(std::size_t k) const { return {vx_m_per_s[k], vy_m_per_s[k]}; }
};

struct Tool {
    ToolSettings settings;           // shape and motion (a copy: a World owns all it needs)
    std::vector<Box> piece_boxes_m;  // bounding box of each piece at the nominal position
    Vec2 offset_m{};                 // current displacement from the nominal position
    Vec2 velocity_m_per_s{};         // velocity on the current step (motion.hpp)
    // What the soil exerts on the tool during the last step, and its history.
    Vec2 force_N{};
    double moment_Nm = 0.0;       // about the tool's nominal origin shifted by offset_m
    double peak_force_N = 0.0;    // largest |force| so far
    Vec2 peak_abs_force_N{};      // largest |Fx| and |Fy| so far
    double work_on_soil_J = 0.0;  // sum of -force . velocity dt
};

struct World {
    Discs discs;
    bonds::BondTable bonds;
    std::vector<Tool> tools;
    double time_s = 0.0;  // simulated time of the run (settling excluded)
    std::int64_t step = 0;
    std::size_t touching_pairs = 0;  // disc-disc pairs with overlap > 0 after the last step
    std::size_t tool_contacts = 0;   // disc-tool contacts after the last step
};

// Kinetic energy of translation and rotation, J.
double kinetic_energy_J(const Discs& discs);

// Tools of a scenario at their starting pose (t = 0).
std::vector<Tool> tools_at_start(const Scenario& scenario);

}  // namespace soilbin
