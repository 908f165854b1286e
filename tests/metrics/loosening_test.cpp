// Loosening: the 2D porosity of the zone's cells at the end against bonding time.
#include <catch2/catch.hpp>

#include <numbers>

#include "metrics/loosening.hpp"

using namespace soilbin;
using namespace soilbin::metrics;

TEST_CASE("discs leaving a zone raise its porosity by their area over the zone's", "[metrics][loosening]") {
    CellGrid grid;  // 10 x 10 cells of 1 cm from the origin
    grid.nx = grid.ny = 10;
    FailureZone zone;  // the 2 x 2 cells at columns 3-4, rows 5-6
    zone.cells = {grid.index(3, 5), grid.index(4, 5), grid.index(3, 6), grid.index(4, 6)};
    zone.area_m2 = 4e-4;
    pictures::DiscPositions initial;
    for (std::size_t c : zone.cells) {
        initial.centre_m.push_back(grid.centre(c));
        initial.r_m.push_back(0.004);
    }
    initial.centre_m.push_back({0.085, 0.085});  // outside the zone: never counts
    initial.r_m.push_back(0.004);
    pictures::DiscPositions final = initial;
    final.centre_m[0].y += 0.05;  // two discs thrown out of the zone
    final.centre_m[1].x += 0.05;
    const double disc = std::numbers::pi * 0.004 * 0.004;
    const Loosening l = loosening(grid, zone, initial, final);
    CHECK(l.porosity_initial == Approx(1.0 - 4 * disc / 4e-4));
    CHECK(l.porosity_final == Approx(1.0 - 2 * disc / 4e-4));
    CHECK(l.porosity_increase() == Approx(2 * disc / 4e-4));
    CHECK(l.void_area_increase_m2() == Approx(2 * disc));
}
