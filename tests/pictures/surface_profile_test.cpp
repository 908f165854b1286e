// The surface profile: the highest disc top in each 1 cm bin along x.
#include <catch2/catch.hpp>

#include <cmath>

#include "pictures/surface_profile.hpp"

using namespace soilbin;
using namespace soilbin::pictures;

TEST_CASE("the surface is the highest disc top in each bin, NaN where no disc lies", "[pictures][surface]") {
    DiscPositions discs;
    auto add = [&](double x, double y, double r) {
        discs.centre_m.push_back({x, y});
        discs.r_m.push_back(r);
    };
    add(0.003, -0.010, 0.004);   // bin 15 ([0, 1) cm): top -6 mm
    add(0.006, 0.002, 0.0035);   // bin 15: top 5.5 mm, the highest
    add(-0.15, -0.004, 0.004);   // on the left wall: bin 0
    add(0.15, -0.020, 0.004);    // on the right wall: the last bin, not past it
    add(-0.0001, 0.030, 0.004);  // just left of x = 0: bin 14
    const SurfaceProfile p = surface_profile(discs, 0.30);
    REQUIRE(p.x_m.size() == 30);
    REQUIRE(p.top_m.size() == 30);
    CHECK(p.x_m[0] == Approx(-0.145));
    CHECK(p.x_m[15] == Approx(0.005));
    CHECK(p.top_m[15] == Approx(0.0055));
    CHECK(p.top_m[0] == Approx(0.0));
    CHECK(p.top_m[29] == Approx(-0.016));
    CHECK(p.top_m[14] == Approx(0.034));
    CHECK(std::isnan(p.top_m[1]));
    CHECK(std::isnan(p.top_m[28]));
}

TEST_CASE("the bin width divides the bin exactly", "[pictures][surface]") {
    DiscPositions none;
    const SurfaceProfile p = surface_profile(none, 1.605, 0.01);  // 160.5 bins -> 160 (or 161) of ~1 cm
    REQUIRE(!p.x_m.empty());
    const double step = p.x_m[1] - p.x_m[0];
    CHECK(step * static_cast<double>(p.x_m.size()) == Approx(1.605));
    CHECK(step == Approx(0.01).epsilon(0.01));
}
