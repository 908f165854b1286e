#pragma once
// How a bond ended (section 2.4): the three failure cases of the paper.
#include <cstdint>
#include <string_view>

namespace soilbin::bonds {

enum class FailureMode : std::uint8_t {
    none = 0,           // still intact (or never bonded)
    tensile,            // eq. 1 violated: overlap below -d_c (r_i + r_j); then eqs. 7-8
    shear_compression,  // eq. 5 violated under compression; then eq. 9 (friction stays)
    shear_tension,      // eq. 6 violated under tension; then eqs. 7-8
};

inline constexpr int kFailureModeCount = 4;

constexpr std::string_view failure_mode_name(FailureMode mode) {
    switch (mode) {
        case FailureMode::none: return "none";
        case FailureMode::tensile: return "tensile";
        case FailureMode::shear_compression: return "shear_compression";
        case FailureMode::shear_tension: return "shear_tension";
    }
    return "unknown";
}

}  // namespace soilbin::bonds
