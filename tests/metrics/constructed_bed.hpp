#pragma once
// A hand-made bed for the metrics tests: a square lattice of discs 4 mm apart
// (r = 2.5 mm, so the lowest disc bottom is at y = 0) in a bin 0.40 m wide
// (100 columns) and 50 rows high (surface near 0.20 m) unless told, each disc bonded to its right and upper
// neighbour. The offsets keep every bond midpoint off the 1 cm cell edges.
#include <functional>
#include <vector>

#include "metrics/metrics_input.hpp"

namespace soilbin::metrics::test {

inline constexpr int kColumns = 100, kRows = 50;

inline MetricsInput lattice_bed(int rows = kRows, int columns = kColumns) {
    MetricsInput in;
    in.bin_width_m = 0.004 * columns;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            in.initial.centre_m.push_back({-0.5 * in.bin_width_m + 0.0025 + 0.004 * i, 0.0025 + 0.004 * j});
            in.initial.r_m.push_back(0.0025);
        }
    auto id = [=](int i, int j) { return static_cast<std::size_t>(j * columns + i); };
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            if (i + 1 < columns) in.bonds.push_back({id(i, j), id(i + 1, j)});
            if (j + 1 < rows) in.bonds.push_back({id(i, j), id(i, j + 1)});
        }
    in.final = in.initial;
    return in;
}

inline Vec2 midpoint(const MetricsInput& in, const pictures::SavedBond& b) {
    return 0.5 * (in.initial.centre_m[b.i] + in.initial.centre_m[b.j]);
}

// Breaks (in tension, at t = 0.1 s) every bond whose midpoint satisfies `where`; returns how many.
inline int break_where(MetricsInput& in, const std::function<bool(Vec2)>& where) {
    int n = 0;
    for (auto& b : in.bonds)
        if (b.mode == bonds::FailureMode::none && where(midpoint(in, b))) {
            b.mode = bonds::FailureMode::tensile;
            b.failure_time_s = 0.1;
            ++n;
        }
    return n;
}

// A vertical shank 1 cm wide centred on x = 0, from its tip at y = 0.10 m up out of the bed.
inline ToolAtStart shank(double x_m = 0.0) {
    ToolAtStart t;
    t.name = "shank";
    t.pieces_m = {{{x_m - 0.005, 0.10}, {x_m + 0.005, 0.10}, {x_m + 0.005, 0.30}, {x_m - 0.005, 0.30}}};
    return t;
}

}  // namespace soilbin::metrics::test
