// World-to-pixel mapping of the bin pictures: the bin's walls at the margins,
// the surface on the row the frame puts it, y downwards.
#include <catch2/catch.hpp>

#include "pictures/bin_picture.hpp"
#include "pictures/pixel_map.hpp"
#include "pictures/render_results.hpp"

using namespace soilbin;
using namespace soilbin::pictures;

TEST_CASE("the bin's walls map to the picture's edges and y = 0 to its row", "[pictures]") {
    const PixelMap map = bin_pixel_map(1.6, 2000, 0, 0.1, -0.4);
    CHECK(map.px_per_m == Approx(1250.0));
    CHECK(map.width_px == 2000);
    CHECK(map.height_px == 625);  // 0.5 m at 1250 px/m
    CHECK(map.to_px({-0.8, 0.0}).x == Approx(0.0).margin(1e-9));
    CHECK(map.to_px({0.8, 0.0}).x == Approx(2000.0));
    CHECK(map.to_px({0.0, 0.0}).y == Approx(125.0));            // 0.1 m below the top
    CHECK(map.to_px({0.0, -0.4}).y == Approx(625.0));           // the floor on the last row
    CHECK(map.to_px({0.0, 0.05}).y < map.to_px({0.0, 0.0}).y);  // up in the world is up in the picture
}

TEST_CASE("margins shift the walls inwards by the same pixels on both sides", "[pictures]") {
    const PixelMap map = bin_pixel_map(1.6, 2000, 30, 0.0, -0.4);
    CHECK(map.width_px == 2060);
    CHECK(map.to_px({-0.8, 0.0}).x == Approx(30.0));
    CHECK(map.to_px({0.8, 0.0}).x == Approx(map.width_px - 30.0));
}

TEST_CASE("the pictures of a run put the 1.6 m bin on 2000 px, the caption band above the highest point",
          "[pictures]") {
    BinSettings bin;
    bin.width_m = 1.6;
    bin.depth_m = 0.4;
    const double highest_m = 0.085;  // a shank's top at its highest
    const PixelMap map = picture_map(bin, highest_m);
    CHECK(map.to_px({0.8, 0.0}).x - map.to_px({-0.8, 0.0}).x == Approx(2000.0));
    CHECK(map.to_px({0.0, highest_m}).y > 60.0);  // room for the time and the scale bar
    CHECK(map.to_px({0.0, -0.4}).y < map.height_px);
}

TEST_CASE("the scale bar is 1, 2 or 5 times a power of ten cm, about a tenth of the bin", "[pictures]") {
    CHECK(scale_bar_length_m(1.6) == Approx(0.10));
    CHECK(scale_bar_length_m(0.3) == Approx(0.02));
    CHECK(scale_bar_length_m(0.5) == Approx(0.05));
}
