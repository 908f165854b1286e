#include "simulation/energy_guard.hpp"

#include <cmath>
#include <cstdio>

namespace soilbin {

namespace {

constexpr double kFactor = 100.0, kFloor_J = 1.0;

// The disc with the most kinetic energy, or the first with a NaN.
std::size_t worst_disc(const Discs& d) {
    std::size_t worst = 0;
    double most = -1.0;
    for (std::size_t k = 0; k < d.size(); ++k) {
        const double v2 = d.vx_m_per_s[k] * d.vx_m_per_s[k] + d.vy_m_per_s[k] * d.vy_m_per_s[k];
        if (!std::isfinite(v2) || !std::isfinite(d.x_m[k]) || !std::isfinite(d.y_m[k])) return k;
        if (d.m_kg[k] * v2 > most) most = d.m_kg[k] * v2, worst = k;
    }
    return worst;
}

std::string text(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", v);
    return buffer;
}

}  // namespace

EnergyGuard::EnergyGuard(const Scenario& s, const World& start)
    : gravity_m_per_s2_(s.run.gravity_m_per_s2), floor_y_m_(-s.bin.depth_m), dt_s_(s.run.dt_s) {
    const Discs& d = start.discs;
    for (std::size_t k = 0; k < d.size(); ++k) {
        potential_J_ += d.m_kg[k] * gravity_m_per_s2_ * std::max(0.0, d.y_m[k] - floor_y_m_);
        // A prescribed disc keeps its velocity: its energy is the run's from the start.
        if (d.prescribed[k])
            potential_J_ += 0.5 * d.m_kg[k] * (d.vx_m_per_s[k] * d.vx_m_per_s[k] + d.vy_m_per_s[k] * d.vy_m_per_s[k]);
    }
}

void EnergyGuard::check(const World& w, double kinetic_energy_J) const {
    const Discs& d = w.discs;
    double given_J = potential_J_;
    for (const Tool& tool : w.tools) given_J += std::fabs(tool.work_on_soil_J);
    const double bound_J = kFactor * given_J + kFloor_J;
    if (std::isfinite(kinetic_energy_J) && kinetic_energy_J <= bound_J) return;
    const std::size_t k = worst_disc(d);
    const std::string what = std::isfinite(kinetic_energy_J)
                                 ? "the kinetic energy is " + text(kinetic_energy_J) + " J, above " + text(bound_J) +
                                       " J (100 times the bed's potential energy, the tools' work and the prescribed "
                                       "discs' energy, plus 1 J)"
                                 : "the kinetic energy is not a number";
    throw std::runtime_error("the run blew up at step " + std::to_string(w.step) + " (t = " + text(w.time_s) +
                             " s): " + what + "; disc " + std::to_string(k) + " at (" + text(d.x_m[k]) + ", " +
                             text(d.y_m[k]) + ") m moves at (" + text(d.vx_m_per_s[k]) + ", " + text(d.vy_m_per_s[k]) +
                             ") m/s. Try a smaller run.dt_s (now " + text(dt_s_) +
                             " s; `soilbin info` prints the stable bound) or a packing whose discs do not overlap. "
                             "Nothing was written.");
}

}  // namespace soilbin
