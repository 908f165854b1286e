#pragma once
// A small plotting helper on cairo: a frame with labelled axes and nice
// ticks, polylines (NaN breaks a line) and a legend. Enough for the plots of
// a run (run_plots.hpp); each plot is a PlotSpec drawn into a rectangle.
#include <optional>
#include <string>
#include <vector>

#include <cairo.h>

#include "pictures/colours.hpp"

namespace soilbin::pictures {

// Tick positions for an axis over [lo, hi]: multiples of the smallest step of
// 1, 2 or 5 times a power of ten that gives at most max_ticks ticks inside.
// 0..1.3 -> 0, 0.2, ..., 1.2.
std::vector<double> nice_ticks(double lo, double hi, int max_ticks = 8);
// The tick step nice_ticks uses.
double nice_step(double lo, double hi, int max_ticks = 8);
// A tick label with as many decimals as the step needs: 0.2 -> "0.2", 1000 -> "1000".
std::string tick_label(double value, double step);

struct Series {
    std::string name;  // empty: not in the legend
    std::vector<double> x, y;
    Rgb colour;
    double width_px = 2.0;
    bool dashed = false;
};

// Where the legend sits inside the frame: where the curves leave room.
enum class LegendPlace { top_right, top_left, bottom_right, bottom_centre };

struct PlotSpec {
    std::string title;
    std::string x_label, y_label;  // with units: "time t (s)"
    std::vector<Series> series;
    // Axis ranges; absent: the data's range (x) or its range widened to ticks (y).
    std::optional<std::pair<double, double>> x_range, y_range;
    bool y_includes_zero = false;
    LegendPlace legend = LegendPlace::top_right;
};

struct Rect {
    double x = 0, y = 0, width = 0, height = 0;
};

// Draws title, axes, ticks, grid, the series and the legend inside `area`.
void draw_plot(cairo_t* cr, Rect area, const PlotSpec& plot);

}  // namespace soilbin::pictures
