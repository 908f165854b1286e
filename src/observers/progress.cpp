#include "observers/progress.hpp"

#include <cstdio>

namespace soilbin {

void Progress::update(const std::string& phase, double t_s, double t_end_s, std::int64_t steps, const World& w) {
    if (!enabled_) return;
    if (phase != last_phase_) {
        last_phase_ = phase;
        last_steps_ = steps;
        last_ = std::chrono::steady_clock::now();
    }
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - last_).count();
    if (elapsed < 1.0) return;
    const double rate = static_cast<double>(steps - last_steps_) / elapsed;
    using bonds::FailureMode;
    std::fprintf(stderr,
                 "[%s] t = %.3f / %.3f s  %6.0f steps/s  %zu discs  KE %.3g J  bonds broken: tensile %zu, "
                 "shear-compression %zu, shear-tension %zu\n",
                 phase.c_str(), t_s, t_end_s, rate, w.discs.size(), kinetic_energy_J(w.discs),
                 w.bonds.broken_count(FailureMode::tensile), w.bonds.broken_count(FailureMode::shear_compression),
                 w.bonds.broken_count(FailureMode::shear_tension));
    last_ = now;
    last_steps_ = steps;
}

void Progress::message(const std::string& text) const {
    if (enabled_) std::fprintf(stderr, "%s\n", text.c_str());
}

void Progress::warning(const std::string& text) const { std::fprintf(stderr, "warning: %s\n", text.c_str()); }

}  // namespace soilbin
