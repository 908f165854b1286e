#pragma once
// The palette shared by the pictures and the plots.
#include <algorithm>
#include <array>
#include <cmath>

#include <cairo.h>

#include "bonds/failure_mode.hpp"

namespace soilbin::pictures {

struct Rgb {
    double r = 0, g = 0, b = 0;
};

inline void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

inline constexpr Rgb kBackground{1.0, 1.0, 1.0};
inline constexpr Rgb kInk{0.0, 0.0, 0.0};         // intact bonds, text, axes
inline constexpr Rgb kTool{0.22, 0.27, 0.36};     // tools: steel, solid
inline constexpr Rgb kSurface{0.25, 0.45, 0.75};  // the initial surface, dashed
inline constexpr Rgb kWall{0.45, 0.45, 0.45};
inline constexpr Rgb kGrid{0.88, 0.88, 0.88};

// One colour per failure mode, told apart also by colour-blind readers
// (Okabe-Ito vermilion, blue, bluish green).
inline Rgb mode_colour(bonds::FailureMode mode) {
    switch (mode) {
        case bonds::FailureMode::tensile: return {0.84, 0.37, 0.0};
        case bonds::FailureMode::shear_compression: return {0.0, 0.45, 0.70};
        case bonds::FailureMode::shear_tension: return {0.0, 0.62, 0.45};
        case bonds::FailureMode::none: break;
    }
    return kInk;
}

// Failure-zone outlines, one per tool in the scenario's order: Okabe-Ito
// reddish purple, orange and sky blue, apart from the failure-mode colours.
inline Rgb zone_colour(std::size_t tool) {
    static constexpr std::array<Rgb, 3> colours{Rgb{0.80, 0.47, 0.65}, Rgb{0.90, 0.62, 0.0}, Rgb{0.34, 0.71, 0.91}};
    return colours[tool % colours.size()];
}

// Series colours for the plots, in order.
inline Rgb series_colour(std::size_t k) {
    static constexpr std::array<Rgb, 6> colours{Rgb{0.0, 0.45, 0.70},  Rgb{0.84, 0.37, 0.0}, Rgb{0.0, 0.62, 0.45},
                                                Rgb{0.80, 0.47, 0.65}, Rgb{0.90, 0.62, 0.0}, Rgb{0.34, 0.71, 0.91}};
    return colours[k % colours.size()];
}

// Viridis, by its five quarter points, for a value in [0, 1].
inline Rgb viridis(double v) {
    static constexpr std::array<Rgb, 5> stops{Rgb{0.267, 0.005, 0.329}, Rgb{0.231, 0.322, 0.545},
                                              Rgb{0.129, 0.569, 0.549}, Rgb{0.369, 0.788, 0.384},
                                              Rgb{0.993, 0.906, 0.144}};
    const double s = std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0) * (stops.size() - 1);
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(s), stops.size() - 2);
    const double f = s - static_cast<double>(k);
    const Rgb a = stops[k], b = stops[k + 1];
    return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

}  // namespace soilbin::pictures
