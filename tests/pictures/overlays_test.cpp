// What the pictures lay over the bonds: discs coloured by speed, and the
// failure zones with their planes, each on a hand-made state drawn straight
// onto an image, its pixels read back where the colour must show.
#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include <cairo.h>

#include "pictures/bin_picture.hpp"
#include "pictures/colours.hpp"
#include "pictures/saved_run.hpp"
#include "pictures/zone_outlines.hpp"

using namespace soilbin;
using namespace soilbin::pictures;
namespace fs = std::filesystem;

namespace {

// A 10 cm x 5 cm bin with no tools.
Scenario empty_bin() {
    Scenario s;
    s.bin.width_m = 0.10;
    s.bin.depth_m = 0.05;
    return s;
}

struct Picture {
    Picture(const Scenario& s, const BinState& state, const DiscPositions& initial, const PictureOptions& options)
        : map(picture_map(s.bin, 0.0)),
          surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, map.width_px, map.height_px)) {
        cairo_t* cr = cairo_create(surface);
        draw_bin_picture(cr, map, s, state, initial, {}, options);
        cairo_destroy(cr);
        cairo_surface_flush(surface);
    }
    ~Picture() { cairo_surface_destroy(surface); }
    std::array<int, 3> rgb(Vec2 at_m) const {
        const Vec2 px = map.to_px(at_m);
        const auto* data = cairo_image_surface_get_data(surface);
        const int stride = cairo_image_surface_get_stride(surface);
        const auto p = *reinterpret_cast<const std::uint32_t*>(data + static_cast<int>(px.y) * stride +
                                                               4 * static_cast<int>(px.x));
        return {static_cast<int>((p >> 16) & 255), static_cast<int>((p >> 8) & 255), static_cast<int>(p & 255)};
    }
    PixelMap map;
    cairo_surface_t* surface;
};

bool near_colour(std::array<int, 3> got, Rgb want, int tolerance = 20) {
    return std::abs(got[0] - static_cast<int>(255 * want.r)) <= tolerance &&
           std::abs(got[1] - static_cast<int>(255 * want.g)) <= tolerance &&
           std::abs(got[2] - static_cast<int>(255 * want.b)) <= tolerance;
}

}  // namespace

TEST_CASE("colouring by speed fills a fast disc at the top of the scale and a still one at its foot",
          "[pictures][overlays]") {
    const Scenario s = empty_bin();
    DiscPositions discs;
    discs.centre_m = {{-0.03, -0.02}, {0.02, -0.02}};
    discs.r_m = {0.004, 0.004};
    discs.velocity_m_per_s = {{0.0, 0.0}, {0.3, -0.4}};  // 0.5 m/s: the top of a 0.5 m/s scale
    BinState state;
    state.discs = &discs;
    PictureOptions options;
    options.colour_speed = true;
    options.speed_full_scale_m_per_s = 0.5;
    const Picture picture(s, state, discs, options);
    const auto fast = picture.rgb({0.02, -0.02}), still = picture.rgb({-0.03, -0.02});
    CHECK(fast[2] < fast[1] - 60);  // yellow: the top of viridis
    CHECK(still[1] < still[0]);     // purple: its foot
    CHECK(still[1] < still[2]);
    CHECK(fast != still);

    // A state without velocities (an old file) is drawn without the tints.
    DiscPositions old = discs;
    old.velocity_m_per_s.clear();
    state.discs = &old;
    const Picture plain(s, state, old, options);
    CHECK(plain.rgb({0.02, -0.02}) == std::array<int, 3>{255, 255, 255});
}

TEST_CASE("a particle file is read with its velocities, and one without them still reads", "[pictures][overlays]") {
    const fs::path dir = fs::temp_directory_path() / "soilbin-overlays-test-particles";
    fs::create_directories(dir);
    std::ofstream(dir / "new.csv") << "id,type,x_m,y_m,r_m,m_kg,vx_m_per_s,vy_m_per_s,w_rad_per_s,angle_rad\n"
                                      "0,0,0.01,0.02,0.004,0.03,0.3,-0.4,0,0\n";
    std::ofstream(dir / "old.csv") << "id,x_m,y_m,r_m\n0,0.01,0.02,0.004\n";
    const DiscPositions with = read_particles(dir / "new.csv"), without = read_particles(dir / "old.csv");
    REQUIRE(with.has_velocities());
    CHECK(with.velocity_m_per_s[0].x == Approx(0.3));
    CHECK(with.velocity_m_per_s[0].y == Approx(-0.4));
    CHECK_FALSE(without.has_velocities());
    CHECK(without.centre_m[0].y == Approx(0.02));
    std::ofstream(dir / "bad.csv") << "id,x_m,r_m\n0,0.01,0.004\n";
    CHECK_THROWS_WITH(read_particles(dir / "bad.csv"), Catch::Contains("y_m"));
    fs::remove_all(dir);
}

TEST_CASE("a failure zone is outlined along its cell edges and its plane drawn from the tip, in the tool's colour",
          "[pictures][overlays]") {
    const Scenario s = empty_bin();
    // 1 cm cells over the bin; the zone is a block 3 cells wide, 2 high, one cell in from the left wall.
    metrics::CellGrid grid;
    grid.origin_m = {-0.05, -0.05};
    grid.cell_m = 0.01;
    grid.nx = 10;
    grid.ny = 5;
    metrics::FailureZone zone;
    for (int y = 1; y <= 2; ++y)
        for (int x = 1; x <= 3; ++x) zone.cells.push_back(grid.index(x, y)), zone.boundary.push_back(grid.index(x, y));
    ZoneOutline outline;
    outline.edges_m = zone_edges_m(grid, zone);
    CHECK(outline.edges_m.size() == 10);  // its perimeter: 3 + 3 + 2 + 2 cell edges

    // A plane rising at 45 degrees to the right of a tip at (0.01, -0.04), to the top of four rows.
    metrics::FailurePlane plane;
    plane.enclosing_from_m = {0.01, -0.04};
    plane.angle_is_left = false;
    plane.enclosing_widening_per_rise = 1.0;
    plane.enclosing_deg = 45.0;
    plane.enclosing_top_y_m = 0.0;
    set_plane(outline, plane);
    REQUIRE(outline.has_plane);
    CHECK(outline.plane_from_m.x == Approx(0.01));
    CHECK(outline.plane_to_m.y == Approx(0.0).margin(1e-12));  // the top of the highest row
    CHECK(outline.plane_to_m.x == Approx(0.05));
    plane.angle_is_left = true;  // the same plane on a left outer side rises to the left
    ZoneOutline left;
    set_plane(left, plane);
    CHECK(left.plane_to_m.x == Approx(-0.03));

    DiscPositions none;
    BinState state;
    state.discs = &none;
    PictureOptions options;
    options.zones = {outline};
    const Picture picture(s, state, none, options);
    // The middle of the zone's bottom edge (y = -0.04) and of its right edge (x = -0.01).
    CHECK(near_colour(picture.rgb({-0.025, -0.04}), zone_colour(0)));
    CHECK(near_colour(picture.rgb({-0.01, -0.025}), zone_colour(0)));
    CHECK(near_colour(picture.rgb({0.03, -0.02}), zone_colour(0)));             // on the plane, halfway up
    CHECK(picture.rgb({-0.025, -0.025}) == std::array<int, 3>{255, 255, 255});  // inside: left clear
}
