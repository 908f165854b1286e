#pragma once
// One line of progress on stderr about once a second of wall time, so that a
// long run shows where it is: phase, simulated time, steps per second, bonds broken.
#include <chrono>
#include <cstdint>
#include <string>

#include "state/world.hpp"

namespace soilbin {

class Progress {
public:
    explicit Progress(bool enabled) : enabled_(enabled) {}
    // Call every step; prints at most once per interval.
    void update(const std::string& phase, double t_s, double t_end_s, std::int64_t steps, const World& world);
    void message(const std::string& text) const;
    // Printed whether or not progress is enabled: something the user must know.
    void warning(const std::string& text) const;

private:
    bool enabled_;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
    std::int64_t last_steps_ = 0;
    std::string last_phase_;
};

}  // namespace soilbin
