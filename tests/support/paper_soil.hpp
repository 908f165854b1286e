#pragma once
// Table 2's soil, written once for the tests that build worlds by hand
// (micro cases), in a bin large enough that the walls stay out of the way.
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "scenario/scenario.hpp"
#include "state/world.hpp"

namespace soilbin::testing {

inline Scenario paper_soil_scenario() {
    Scenario s;
    s.name = "micro";
    s.run.duration_s = 0.01;
    s.run.dt_s = 4.0e-5;  // Table 2
    s.run.gravity_m_per_s2 = 0.0;
    s.bin.width_m = 1.0;
    s.bin.depth_m = 1.0;
    s.bin.wall_friction_deg = 50.9;
    s.packing.kind = PackingKind::file;
    s.packing.diameters_m = {0.008, 0.007};  // Table 2
    s.packing.masses_kg = {0.0302, 0.0230};  // Table 2
    s.contact.kn_N_per_m = 9.0e5;            // k_np
    s.contact.kt_N_per_m = 6.75e5;           // k_t
    s.contact.ks_N_per_m = 9.0e4;            // k_sp
    s.contact.friction_deg = 50.9;           // phi
    s.contact.cohesion_N = 65.9;             // C
    s.contact.dc = 0.005;                    // d_c
    return s;
}

// Table 2's soil in a bin of width_m x depth_m filled to fill_height_m with a
// lattice of the two element types in the given fractions.
inline Scenario lattice_scenario(double width_m, double depth_m, double fill_height_m, std::vector<double> fractions) {
    Scenario s = paper_soil_scenario();
    s.bin.width_m = width_m;
    s.bin.depth_m = depth_m;
    s.packing.kind = PackingKind::lattice;
    s.packing.fractions = std::move(fractions);
    s.packing.fill_height_m = fill_height_m;
    return s;
}

inline double tan_deg(double deg) { return std::tan(deg * std::numbers::pi / 180.0); }

// Adds a 7 mm disc (type 1) at p.
inline std::size_t add_small_disc(World& w, Vec2 p) {
    w.discs.add(p, 0.0035, 0.0230, 1);
    return w.discs.size() - 1;
}

}  // namespace soilbin::testing
