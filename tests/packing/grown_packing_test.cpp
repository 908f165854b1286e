// The random loose start of a grown bed (packing.kind = "grown"), and the bed
// it grows into: no overlaps at the start, the count the solid fraction asks
// for, the exact type mix, and a bed without a lattice once grown.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "packing/packing.hpp"
#include "simulation/grow_bed.hpp"
#include "support/paper_soil.hpp"

using namespace soilbin;

namespace {
Scenario grown_scenario() {
    Scenario s = testing::lattice_scenario(0.2, 0.1, 0.11, {0.25, 0.75});
    s.packing.kind = PackingKind::grown;
    s.packing.solid_fraction = 0.8;
    s.packing.grow_start_ratio = 0.7;
    s.run.seed = 5;
    return s;
}
}  // namespace

TEST_CASE("a grown bed starts with the count its solid fraction asks for, at the start's radii, apart",
          "[packing][grown]") {
    const Scenario s = grown_scenario();
    // 0.8 x 0.2 m x 0.11 m over the mix's mean disc area, 0.25 x pi 4^2 + 0.75 x pi 3.5^2 mm^2 = 41.43 mm^2.
    const double mean_area_m2 = std::numbers::pi * (0.25 * 0.004 * 0.004 + 0.75 * 0.0035 * 0.0035);
    CHECK(grown_disc_count(s) == std::llround(0.8 * 0.2 * 0.11 / mean_area_m2));
    CHECK(grown_disc_count(s) == 425);
    const Discs d = grown_start(s);
    REQUIRE(d.size() == grown_disc_count(s));
    CHECK(std::count(d.type.begin(), d.type.end(), 0) == std::llround(0.25 * d.size()));
    for (std::size_t k = 0; k < d.size(); ++k) {
        CHECK(d.r_m[k] == Approx(0.7 * 0.5 * s.packing.diameters_m[d.type[k]]));
        CHECK(std::fabs(d.x_m[k]) + d.r_m[k] <= 0.1 + 1e-12);
        CHECK(d.y_m[k] - d.r_m[k] >= -0.1 - 1e-12);
        CHECK(d.y_m[k] + d.r_m[k] <= -0.1 + 0.11 + 1e-12);
    }
    std::size_t overlapping = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
        for (std::size_t j = i + 1; j < d.size(); ++j)
            overlapping += std::hypot(d.x_m[j] - d.x_m[i], d.y_m[j] - d.y_m[i]) < d.r_m[i] + d.r_m[j] ? 1 : 0;
    CHECK(overlapping == 0);
}

TEST_CASE("the seed picks a grown bed's start, the same seed the same one", "[packing][grown]") {
    Scenario s = grown_scenario();
    const Discs a = grown_start(s), b = grown_start(s);
    CHECK(a.x_m == b.x_m);
    s.run.seed = 6;
    CHECK(grown_start(s).x_m != a.x_m);
}

TEST_CASE("growth brings every disc to its full radius and inertia, at rest and inside the bin", "[packing][grown]") {
    Scenario s = grown_scenario();
    s.packing.grow_s = 0.02;
    World w;
    w.discs = grown_start(s);
    Progress quiet(false);
    std::int64_t steps = 0;
    w = grow_bed(s, std::move(w), "reference", steps, quiet);
    CHECK(steps > 0);
    double worst_overlap_m = 0.0;
    for (std::size_t k = 0; k < w.discs.size(); ++k) {
        const double r = 0.5 * s.packing.diameters_m[w.discs.type[k]];
        CHECK(w.discs.r_m[k] == r);
        CHECK(w.discs.inertia_kgm2[k] == Approx(0.5 * w.discs.m_kg[k] * r * r));
        CHECK(w.discs.vx_m_per_s[k] == 0.0);
        CHECK(std::fabs(w.discs.x_m[k]) < 0.1);
        CHECK(w.discs.y_m[k] > -0.1);
        for (std::size_t j = k + 1; j < w.discs.size(); ++j)
            worst_overlap_m = std::max(
                worst_overlap_m, w.discs.r_m[k] + w.discs.r_m[j] -
                                     std::hypot(w.discs.x_m[j] - w.discs.x_m[k], w.discs.y_m[j] - w.discs.y_m[k]));
    }
    // The last stage adds 2% of a diameter (0.14 mm) to every contact; what is
    // left after its steps is a small part of that.
    CHECK(worst_overlap_m < 1e-4);
}
