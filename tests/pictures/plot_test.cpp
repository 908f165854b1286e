// The plotting helper: tick choice and labels, and a series drawn where its
// values say.
#include <catch2/catch.hpp>

#include <cmath>

#include "pictures/plot.hpp"

using namespace soilbin::pictures;

namespace {
void check_ticks(const std::vector<double>& ticks, const std::vector<double>& expected) {
    REQUIRE(ticks.size() == expected.size());
    for (std::size_t k = 0; k < ticks.size(); ++k) CHECK(ticks[k] == Approx(expected[k]).margin(1e-12));
}
}  // namespace

TEST_CASE("nice ticks for a run's time axis", "[pictures][plot]") {
    check_ticks(nice_ticks(0.0, 1.3), {0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2});
    check_ticks(nice_ticks(0.0, 0.02), {0.0, 0.005, 0.01, 0.015, 0.02});
    check_ticks(nice_ticks(-37.0, 412.0), {0.0, 100.0, 200.0, 300.0, 400.0});
    check_ticks(nice_ticks(-1500.0, 900.0), {-1500.0, -1000.0, -500.0, 0.0, 500.0});
    CHECK(nice_ticks(0.0, 1.3, 4).size() <= 4);
}

TEST_CASE("tick labels carry the decimals of the step and no negative zero", "[pictures][plot]") {
    CHECK(tick_label(0.2, 0.2) == "0.2");
    CHECK(tick_label(1.2000000000000002, 0.2) == "1.2");
    CHECK(tick_label(1000.0, 500.0) == "1000");
    CHECK(tick_label(0.015, 0.005) == "0.015");
    CHECK(tick_label(-1e-17, 0.2) == "0.0");
}

TEST_CASE("a series is drawn at the pixels its values map to", "[pictures][plot]") {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 800, 600);
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    PlotSpec plot;
    plot.x_label = "x (m)";
    plot.y_label = "y (m)";
    plot.x_range = std::pair{0.0, 1.0};
    plot.y_range = std::pair{0.0, 1.0};
    Series line;
    line.x = {0.0, 1.0};
    line.y = {0.5, 0.5};
    line.colour = {1.0, 0.0, 0.0};
    line.width_px = 4.0;
    plot.series.push_back(line);
    draw_plot(cr, {0, 0, 800, 600}, plot);
    cairo_surface_flush(surface);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    // Down the plot's middle column, the red pixels sit half-way between the frame's top and bottom rows.
    int first_red = -1, last_red = -1, frame_top = -1, frame_bottom = -1;
    const int column = 450;
    for (int row = 0; row < 600; ++row) {
        const auto pixel = *reinterpret_cast<const std::uint32_t*>(data + row * stride + 4 * column);
        const int r = (pixel >> 16) & 255, g = (pixel >> 8) & 255, b = pixel & 255;
        if (r > 200 && g < 60 && b < 60) {
            if (first_red < 0) first_red = row;
            last_red = row;
        }
        // The frame's top is the first dark row (the plot has no title), its
        // bottom the first dark row below the line (the tick labels come later).
        if (r < 100 && g < 100 && b < 100) {
            if (frame_top < 0)
                frame_top = row;
            else if (first_red >= 0 && frame_bottom < 0)
                frame_bottom = row;
        }
    }
    INFO("red " << first_red << ".." << last_red << ", frame " << frame_top << ".." << frame_bottom);
    REQUIRE(first_red >= 0);
    CHECK(0.5 * (first_red + last_red) == Approx(0.5 * (frame_top + frame_bottom)).margin(2.0));
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
}
