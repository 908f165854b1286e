// The rose of bond orientations: directions binned where they belong, the
// sets split by failure mode at the positions of t = 0, and the wedges drawn
// at their angles (and mirrored) in the written file.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include <cairo.h>

#include "pictures/bond_rose.hpp"

using namespace soilbin;
using namespace soilbin::pictures;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec2 at_deg(double deg) { return {0.004 * std::cos(deg * kPi / 180.0), 0.004 * std::sin(deg * kPi / 180.0)}; }

// One pair of discs per bond: the first at the origin, the second at `deg`.
struct HandMade {
    DiscPositions initial;
    std::vector<SavedBond> bonds;
    void add(double deg, bonds::FailureMode mode) {
        initial.centre_m.push_back({0.0, 0.0});
        initial.centre_m.push_back(at_deg(deg));
        initial.r_m.insert(initial.r_m.end(), {0.002, 0.002});
        SavedBond b;
        b.i = initial.size() - 2;
        b.j = initial.size() - 1;
        b.mode = mode;
        if (mode != bonds::FailureMode::none) b.failure_time_s = 0.01;
        bonds.push_back(b);
    }
};

// The red, green and blue of a pixel of an RGB24 or ARGB32 surface.
std::array<int, 3> rgb(cairo_surface_t* surface, double x, double y) {
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    const auto p =
        *reinterpret_cast<const std::uint32_t*>(data + static_cast<int>(y) * stride + 4 * static_cast<int>(x));
    return {static_cast<int>((p >> 16) & 255), static_cast<int>((p >> 8) & 255), static_cast<int>(p & 255)};
}
bool white(const std::array<int, 3>& c) { return c[0] > 245 && c[1] > 245 && c[2] > 245; }

}  // namespace

TEST_CASE("directions fall in 5-degree bins centred on 0, 5, ..., 175, taken modulo 180", "[pictures][rose]") {
    // Bin k holds [5k - 2.5, 5k + 2.5). 0, 2.4 and 179.9 (-0.1) in bin 0;
    // 2.5 opens bin 1; 60 is mid bin 12; 92.4 is in [87.5, 92.5), bin 18;
    // 177.4 in bin 35; 180 is 0 again; -2.6 is 177.4, bin 35; 370 is 10, bin 2.
    const std::vector<std::size_t> counts = rose_counts({0.0, 2.4, 179.9, 2.5, 60.0, 92.4, 177.4, 180.0, -2.6, 370.0});
    REQUIRE(counts.size() == 36);
    std::vector<std::size_t> expected(36, 0);
    expected[0] = 4, expected[1] = 1, expected[2] = 1, expected[12] = 1, expected[18] = 1, expected[35] = 2;
    CHECK(counts == expected);
    // 45-degree bins centred on 0, 45, 90, 135: 10 -> 0, 100 -> 90, 170 -> 0 (-10).
    CHECK(rose_counts({10.0, 100.0, 170.0}, 4) == std::vector<std::size_t>{2, 0, 1, 0});
}

TEST_CASE("the roses count all the bonds and the broken ones by mode, at their directions at t = 0",
          "[pictures][rose]") {
    using bonds::FailureMode;
    HandMade bed;
    for (int k = 0; k < 3; ++k) bed.add(2.0, FailureMode::none);  // bin 0, [-2.5, 2.5)
    bed.add(62.0, FailureMode::tensile);                          // bin 12, [57.5, 62.5)
    bed.add(-57.0, FailureMode::tensile);                         // 123 degrees: bin 25, [122.5, 127.5)
    bed.add(122.0, FailureMode::shear_compression);               // bin 24
    const std::vector<Rose> roses = bond_roses(bed.initial, bed.bonds);
    REQUIRE(roses.size() == 4);
    CHECK(roses[0].total == 6);
    CHECK(roses[0].counts[0] == 3);
    CHECK(roses[0].counts[12] == 1);
    CHECK(roses[0].counts[24] == 1);
    CHECK(roses[0].counts[25] == 1);
    CHECK(roses[1].label == "broken: tensile");
    CHECK(roses[1].total == 2);
    CHECK(roses[1].counts[12] == 1);
    CHECK(roses[1].counts[25] == 1);
    CHECK(roses[2].total == 1);
    CHECK(roses[2].counts[24] == 1);
    CHECK(roses[3].total == 0);
}

TEST_CASE("a rose draws each bin's wedge at its angle and at the opposite one, nothing elsewhere", "[pictures][rose]") {
    // 3 bonds at 45 degrees and 1 at 135: the 45 wedge reaches the full
    // radius, the 135 one a third of it.
    Rose rose;
    rose.label = "test";
    rose.colour = {0.0, 0.45, 0.70};
    rose.counts.assign(36, 0);
    rose.counts[9] = 3;   // [42.5, 47.5)
    rose.counts[27] = 1;  // [132.5, 137.5)
    rose.total = 4;
    const Rect area{0, 0, 640, 780};
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 640, 780);
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    draw_rose(cr, area, rose);
    cairo_surface_flush(surface);
    const RoseFrame f = rose_frame(area);
    auto at = [&](double deg, double fraction) {
        return rgb(surface, f.cx + fraction * f.radius * std::cos(deg * kPi / 180.0),
                   f.cy - fraction * f.radius * std::sin(deg * kPi / 180.0));
    };
    // Inside the wedges (counter-clockwise from +x, y up), away from the rings and spokes.
    for (const double deg : {46.0, 226.0}) {
        INFO(deg);
        const auto c = at(deg, 0.9);
        CHECK_FALSE(white(c));
        CHECK(c[2] > c[0] + 60);  // the rose's blue
    }
    CHECK_FALSE(white(at(136.0, 0.2)));  // the short wedge, near the centre
    CHECK(white(at(136.0, 0.45)));       // beyond its third of the radius
    CHECK(white(at(316.0, 0.45)));
    CHECK(white(at(50.0, 0.9)));  // the neighbouring bins are empty
    CHECK(white(at(40.0, 0.9)));
    CHECK(white(at(-46.0, 0.9)));  // a mirrored y would put the wedge here
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
}

TEST_CASE("bond_rose.png holds one rose per set side by side", "[pictures][rose]") {
    HandMade bed;
    for (int k = 0; k < 4; ++k) bed.add(30.0 * k, bonds::FailureMode::none);
    bed.add(92.0, bonds::FailureMode::shear_tension);
    const fs::path folder = fs::temp_directory_path() / "soilbin-bond-rose-test";
    fs::remove_all(folder);
    fs::create_directories(folder);
    const fs::path written = write_bond_rose(folder, ImageFormat::png, bed.initial, bed.bonds);
    CHECK(written == folder / "bond_rose.png");
    cairo_surface_t* png = cairo_image_surface_create_from_png(written.c_str());
    REQUIRE(cairo_surface_status(png) == CAIRO_STATUS_SUCCESS);
    CHECK(cairo_image_surface_get_width(png) == 4 * 640);
    // The shear-tension rose, the fourth panel: its one bond's wedge at 92
    // degrees (the bin of 90, [87.5, 92.5)), full length; the tensile rose,
    // the second, is empty there.
    const RoseFrame fourth = rose_frame({3 * 640.0, 70.0, 640.0, 780.0}),
                    second = rose_frame({640.0, 70.0, 640.0, 780.0});
    auto at = [&](const RoseFrame& f, double deg) {
        return rgb(png, f.cx + 0.8 * f.radius * std::cos(deg * kPi / 180.0),
                   f.cy - 0.8 * f.radius * std::sin(deg * kPi / 180.0));
    };
    CHECK_FALSE(white(at(fourth, 91.5)));
    CHECK_FALSE(white(at(fourth, 271.5)));
    CHECK(white(at(fourth, 95.0)));
    CHECK(white(at(second, 91.5)));
    cairo_surface_destroy(png);
    fs::remove_all(folder);
}
