#pragma once
// Wall-clock time for what a run reports about itself (never for physics).
#include <chrono>

namespace soilbin {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace soilbin
