// Teaching demo 3 (docs/tutorials/03-beam-in-bending.md): the bonded beam's
// stiffness, read from the load-deflection curve as the tutorial reads it,
// against the hand estimate the tutorial works out.
#include <catch2/catch.hpp>

#include <algorithm>

#include "teaching/teaching_runs.hpp"

using namespace soilbin;

namespace {

// The loader comes down at 2 mm/s; the first bond breaks at about 0.75 mm
// (0.38 s), so 0.3 s gives the straight part of the curve.
const std::vector<std::string> kShort = {"run.duration_s=0.3", "run.snapshots_s=[0.0,0.3]"};

// Initial slope of the loader's force against its displacement, N/m, fitted
// over 0.05-0.5 mm as the tutorial does (the first 0.05 mm carry the
// loader's start from rest).
double beam_stiffness_N_per_m(std::vector<std::string> overrides, const std::string& tag) {
    const auto results = testing::run_demo(testing::teaching_scenario("03-beam-in-bending.toml", overrides), tag);
    auto [offset_y, fy] = testing::timeseries_columns(results, "loader_offset_y_m", "loader_fy_N");
    std::vector<double> deflection(offset_y.size());
    std::transform(offset_y.begin(), offset_y.end(), deflection.begin(), [](double y) { return -y; });
    return testing::fitted_slope(deflection, fy, 0.05e-3, 0.5e-3);
}

}  // namespace

TEST_CASE("demo 3: the beam's stiffness lies within 20% of the beam-theory estimate", "[teaching]") {
    // The tutorial's hand estimate, from the bond springs: a triangular
    // lattice of k_np (compression side) and k_t (tension side) with k_sp,
    // as a Timoshenko beam 48.5 mm deep over a 154 mm span, in series with
    // the loader's and the supports' contact springs: 8.4e4 N/m. It assumes
    // an affine deformation of the lattice (stiffer than the real one) and a
    // bimodular beam; 20% is what such an estimate is worth.
    const double estimate_N_per_m = 8.4e4;
    const double k = beam_stiffness_N_per_m(kShort, "03-table2");
    CHECK(k == Approx(estimate_N_per_m).epsilon(0.20));
}

TEST_CASE("demo 3: doubling every spring of the bonds doubles the beam's stiffness", "[teaching]") {
    // Every stiffness in the beam, and in its contacts with the supports and
    // the loader, is one of k_np, k_t, k_sp (eqs. 2-4): a quasi-static beam
    // scales with them. Doubling k_np alone would not (the tension side stays).
    const double k1 = beam_stiffness_N_per_m(kShort, "03-k1");
    auto doubled = kShort;
    for (const char* spring : {"contact.kn_N_per_m=1.8e6", "contact.kt_N_per_m=1.35e6", "contact.ks_N_per_m=1.8e5"})
        doubled.push_back(spring);
    const double k2 = beam_stiffness_N_per_m(doubled, "03-k2");
    CHECK(k2 / k1 == Approx(2.0).epsilon(0.05));
}

TEST_CASE("demo 3: the beam cracks in tension at the bottom of mid-span first", "[teaching]") {
    const auto results = testing::run_demo(testing::teaching_scenario("03-beam-in-bending.toml"), "03-crack");
    const auto summary = testing::read_summary(results);
    CHECK(summary["bonds_broken"]["tensile"].get<int>() > 5);
    CHECK(summary["bonds_broken"]["shear_compression"] == 0);
    // First failure well past the fitted range (0.5 mm at 0.25 s).
    CHECK(summary["first_failure_time_s"].get<double>() > 0.3);
    const auto bonds = testing::bonds_at_bonding(results);
    const auto first = std::min_element(
        bonds.begin(), bonds.end(), [](const auto& a, const auto& b) { return a.failure_time_s < b.failure_time_s; });
    // Bottom row centres at y = -0.06 m; the loader over x = 0.
    CHECK(std::fabs(first->x_m) < 0.02);
    CHECK(first->y_m < -0.055);
}
