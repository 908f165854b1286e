// The fabric of hand-made bond sets whose answers are worked out by hand in
// the comments: a triangular lattice, a square lattice, a horizontal chain and
// bonds at chosen angles.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "metrics/fabric.hpp"

using namespace soilbin;
using namespace soilbin::metrics;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTight = 1e-12;  // rounding in sums of a few hundred unit vectors

Vec2 at_deg(double deg, double length = 1.0) {
    return {length * std::cos(deg * kPi / 180.0), length * std::sin(deg * kPi / 180.0)};
}

struct Bed {
    std::vector<Vec2> centre_m;
    std::vector<BondEnds> bonds;
};

// A hexagon of a triangular lattice, R sites from its centre to each corner,
// spacing 4 mm, turned by `turn_deg`: sites q a1 + r a2 (a1 at 0, a2 at 60
// degrees) with |q|, |r|, |q + r| <= R, bonded to their six neighbours.
// For R = 2: rows of 3, 4, 5, 4, 3 sites, 19 discs; 2 + 3 + 4 + 3 + 2 = 14
// bonds along each of the three directions, 42 in all.
Bed triangular_hexagon(int radius, double turn_deg = 0.0) {
    Bed bed;
    std::vector<std::pair<int, int>> sites;
    for (int q = -radius; q <= radius; ++q)
        for (int r = -radius; r <= radius; ++r)
            if (std::abs(q + r) <= radius) {
                sites.push_back({q, r});
                bed.centre_m.push_back(q * at_deg(turn_deg, 0.004) + r * at_deg(turn_deg + 60.0, 0.004));
            }
    for (std::size_t a = 0; a < sites.size(); ++a)
        for (std::size_t b = a + 1; b < sites.size(); ++b) {
            const int dq = sites[b].first - sites[a].first, dr = sites[b].second - sites[a].second;
            const bool neighbours = (std::abs(dq) + std::abs(dr) + std::abs(dq + dr)) == 2;  // hex distance 1
            if (neighbours) bed.bonds.push_back({a, b});
        }
    return bed;
}

// An n x n square lattice, spacing 4 mm, bonded along x and y.
Bed square_lattice(int n) {
    Bed bed;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) bed.centre_m.push_back({0.004 * i, 0.004 * j});
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const auto k = static_cast<std::size_t>(j * n + i);
            if (i + 1 < n) bed.bonds.push_back({k, k + 1});
            if (j + 1 < n) bed.bonds.push_back({k, k + static_cast<std::size_t>(n)});
        }
    return bed;
}

// One disc at the origin per bond, bonded to a disc at `deg`: each bond its own pair.
Bed bonds_at(const std::vector<double>& degrees) {
    Bed bed;
    for (const double deg : degrees) {
        bed.centre_m.push_back({0.0, 0.0});
        bed.centre_m.push_back(at_deg(deg, 0.004));
        bed.bonds.push_back({bed.centre_m.size() - 2, bed.centre_m.size() - 1});
    }
    return bed;
}

}  // namespace

TEST_CASE("a triangular lattice has |psi6| = 1, every bond near 0/60/120 degrees and an isotropic fabric",
          "[metrics][fabric]") {
    const Bed bed = triangular_hexagon(2);
    REQUIRE(bed.centre_m.size() == 19);
    REQUIRE(bed.bonds.size() == 42);
    const Fabric f = fabric(bed.centre_m, bed.bonds);
    // 2 * 42 / 19: the edge discs have 3 or 4 bonds, so the whole is below 6.
    CHECK(*f.coordination_number == Approx(84.0 / 19.0).margin(kTight));
    // The 7 discs within one site of the centre have all six neighbours.
    const std::vector<std::size_t> z = bonds_per_disc(bed.centre_m.size(), bed.bonds);
    int interior = 0;
    for (std::size_t k = 0; k < z.size(); ++k)
        if (length(bed.centre_m[k]) < 0.0041) {
            ++interior;
            CHECK(z[k] == 6);
        }
    CHECK(interior == 7);
    // Every bond at a multiple of 60 degrees: each exp(6 i theta) = 1, so
    // every disc (all have >= 3 bonds) has |psi6| = 1.
    CHECK(*f.mean_abs_psi6 == Approx(1.0).margin(kTight));
    CHECK(f.psi6_discs == 19);
    CHECK(*f.fraction_near_lattice == 1.0);
    // 14 bonds each at 0, 60, 120: sum n n^T = 14 * (3/2) I, over 42 bonds F = I / 2.
    CHECK(*f.fxx == Approx(0.5).margin(kTight));
    CHECK(*f.fyy == Approx(0.5).margin(kTight));
    CHECK(*f.fxy == Approx(0.0).margin(kTight));
    CHECK(*f.anisotropy == Approx(0.0).margin(kTight));
    CHECK_FALSE(f.principal_direction_deg.has_value());  // isotropic: no direction
}

TEST_CASE("turning the lattice by 30 degrees keeps |psi6| = 1 and moves every bond off 0/60/120", "[metrics][fabric]") {
    const Bed bed = triangular_hexagon(2, 30.0);
    const Fabric f = fabric(bed.centre_m, bed.bonds);
    // Bonds at 30, 90, 150: each exp(6 i theta) = exp(i 180) = -1, |psi6| = 1 still.
    CHECK(*f.mean_abs_psi6 == Approx(1.0).margin(kTight));
    // 30 degrees from the nearest of 0, 60, 120: none within 7.5.
    CHECK(*f.fraction_near_lattice == 0.0);
    CHECK(*f.anisotropy == Approx(0.0).margin(kTight));
}

TEST_CASE("a square lattice has psi6 = 0 inside, 1/3 on its edges, and half its bonds near 0/60/120",
          "[metrics][fabric]") {
    const Bed bed = square_lattice(5);
    // 5 rows of 4 bonds along x and 5 columns of 4 along y: 40 bonds, 25 discs.
    REQUIRE(bed.bonds.size() == 40);
    const Fabric f = fabric(bed.centre_m, bed.bonds);
    CHECK(*f.coordination_number == Approx(80.0 / 25.0).margin(kTight));
    // exp(6 i theta) at 0, 90, 180, 270 degrees: 1, -1, 1, -1 (6 * 90 = 540 = 180 mod 360).
    // Interior (9 discs, 4 bonds): |1 - 1 + 1 - 1| / 4 = 0. Edge (12 discs,
    // 3 bonds, two opposite and one across): |1 + 1 - 1| / 3 = 1/3. Corner
    // (4 discs, 2 bonds at right angles): |1 - 1| / 2 = 0. Mean over all 25:
    // 12 * (1/3) / 25 = 4/25.
    CHECK(*f.mean_abs_psi6 == Approx(4.0 / 25.0).margin(kTight));
    CHECK(f.psi6_discs == 25);
    // The 20 bonds at 0 degrees are on the lattice, the 20 at 90 lie 30 degrees from 60 and 120.
    CHECK(*f.fraction_near_lattice == 0.5);
    // 20 of each: F = I / 2, isotropic; the tensor cannot tell 4-fold from 6-fold.
    CHECK(*f.anisotropy == Approx(0.0).margin(kTight));
}

TEST_CASE("a horizontal chain has anisotropy 2 along 0 degrees", "[metrics][fabric]") {
    Bed bed;
    for (int k = 0; k < 5; ++k) bed.centre_m.push_back({0.004 * k, -0.1});
    for (std::size_t k = 0; k + 1 < 5; ++k) bed.bonds.push_back({k + 1, k});  // either order is one bond
    const Fabric f = fabric(bed.centre_m, bed.bonds);
    CHECK(*f.coordination_number == Approx(8.0 / 5.0).margin(kTight));
    // F = [[1, 0], [0, 0]]: l1 = 1, l2 = 0, 2 (1 - 0) / (1 + 0) = 2.
    CHECK(*f.fxx == Approx(1.0).margin(kTight));
    CHECK(*f.fyy == Approx(0.0).margin(kTight));
    CHECK(*f.anisotropy == Approx(2.0).margin(kTight));
    CHECK(*f.principal_direction_deg == Approx(0.0).margin(1e-9));
    // The two end discs have one bond and are not counted; the 3 inside have
    // bonds at 0 and 180 degrees: |1 + 1| / 2 = 1.
    CHECK(f.psi6_discs == 3);
    CHECK(*f.mean_abs_psi6 == Approx(1.0).margin(kTight));
    CHECK(*f.fraction_near_lattice == 1.0);
}

TEST_CASE("bonds at known angles give the hand-computed tensor, anisotropy and direction", "[metrics][fabric]") {
    SECTION("0, 45 and 90 degrees") {
        const Bed bed = bonds_at({0.0, 45.0, 90.0});
        const Fabric f = fabric(bed.centre_m, bed.bonds);
        // n n^T: [[1, 0], [0, 0]] + [[1/2, 1/2], [1/2, 1/2]] + [[0, 0], [0, 1]] = [[3/2, 1/2], [1/2, 3/2]];
        // over 3: [[1/2, 1/6], [1/6, 1/2]], eigenvalues 1/2 +/- 1/6, 2 (1/3) / 1 = 2/3, along 45 degrees.
        CHECK(*f.fxx == Approx(0.5).margin(kTight));
        CHECK(*f.fxy == Approx(1.0 / 6.0).margin(kTight));
        CHECK(*f.fyy == Approx(0.5).margin(kTight));
        CHECK(*f.anisotropy == Approx(2.0 / 3.0).margin(kTight));
        CHECK(*f.principal_direction_deg == Approx(45.0).margin(1e-9));
        CHECK(*f.fraction_near_lattice == Approx(1.0 / 3.0).margin(kTight));  // only the 0
        CHECK(*f.coordination_number == Approx(1.0).margin(kTight));          // 3 bonds, 6 discs
        CHECK_FALSE(f.mean_abs_psi6.has_value());                             // no disc has 2 bonds
        CHECK(f.psi6_discs == 0);
    }
    SECTION("30 and 150 degrees") {
        const Bed bed = bonds_at({30.0, 150.0});
        const Fabric f = fabric(bed.centre_m, bed.bonds);
        // cos^2 30 = 3/4, sin^2 30 = 1/4, the xy terms +/- sqrt(3)/4 cancel:
        // F = [[3/4, 0], [0, 1/4]], 2 (1/2) / 1 = 1 along 0 degrees.
        CHECK(*f.fxx == Approx(0.75).margin(kTight));
        CHECK(*f.fxy == Approx(0.0).margin(kTight));
        CHECK(*f.anisotropy == Approx(1.0).margin(kTight));
        CHECK(*f.principal_direction_deg == Approx(0.0).margin(1e-9));
    }
    SECTION("one bond pointing down at -10 degrees leans along 170, in [0, 180)") {
        const Fabric f = fabric({{0.0, 0.0}, at_deg(-10.0, 0.004)}, {{0, 1}});
        CHECK(*f.anisotropy == Approx(2.0).margin(kTight));
        CHECK(*f.principal_direction_deg == Approx(170.0).margin(1e-9));
        CHECK(bond_direction_deg({0.0, 0.0}, at_deg(-10.0)) == Approx(170.0).margin(1e-9));
        CHECK(bond_direction_deg(at_deg(-10.0), {0.0, 0.0}) == Approx(170.0).margin(1e-9));
    }
}

TEST_CASE("near the lattice means within 7.5 degrees of 0, 60 or 120 modulo 180", "[metrics][fabric]") {
    // On: 7 and 173 (7 from 180, i.e. 0), 53 and 67 (7 from 60), 127 (7 from 120), -5 (175).
    for (const double deg : {0.0, 7.0, 173.0, 53.0, 67.0, 127.0, -5.0, 7.5, 52.5}) {
        INFO(deg);
        CHECK(near_lattice_direction(deg));
    }
    // Off: 8 and 172 (8 from 0), 52 and 68, 112, 90, 30.
    for (const double deg : {8.0, 172.0, 52.0, 68.0, 112.0, 90.0, 30.0}) {
        INFO(deg);
        CHECK_FALSE(near_lattice_direction(deg));
    }
    // 4 bonds, 2 on (7 and 127) and 2 off (30 and 90): 1/2.
    const Bed bed = bonds_at({7.0, 30.0, 90.0, 127.0});
    CHECK(*fabric(bed.centre_m, bed.bonds).fraction_near_lattice == 0.5);
}

TEST_CASE("an empty bed has no fabric to report", "[metrics][fabric]") {
    const Fabric none = fabric({}, {});
    CHECK_FALSE(none.coordination_number.has_value());
    CHECK_FALSE(none.anisotropy.has_value());
    const Fabric unbonded = fabric({{0.0, 0.0}, {0.01, 0.0}}, {});
    CHECK(*unbonded.coordination_number == 0.0);
    CHECK_FALSE(unbonded.mean_abs_psi6.has_value());
    CHECK_FALSE(unbonded.fraction_near_lattice.has_value());
    CHECK_FALSE(unbonded.principal_direction_deg.has_value());
}
