// Derived quantities for the paper's parameters (Table 2, section 2.5): the
// dashpots sqrt(2 m_2 k) and the time-step bounds that decide which runs are
// refused. The expected numbers are worked by hand in the comments.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "scenario/derived.hpp"
#include "scenario/load_scenario.hpp"

using namespace soilbin;

namespace {

// Table 2, built directly so that these tests do not depend on the loader.
Scenario paper_parameters() {
    Scenario s;
    s.run.dt_s = 4.0e-5;
    s.packing.diameters_m = {0.008, 0.007};
    s.packing.masses_kg = {0.0302, 0.0230};
    s.contact.kn_N_per_m = 9.0e5;
    s.contact.kt_N_per_m = 6.75e5;
    s.contact.ks_N_per_m = 9.0e4;
    s.contact.friction_deg = 50.9;
    s.contact.cohesion_N = 65.9;
    s.contact.dc = 0.005;
    return s;
}

const std::filesystem::path kTwoShanks =
    std::filesystem::path(SOILBIN_SOURCE_DIR) / "scenarios/paper/two-curved-shanks.toml";

}  // namespace

TEST_CASE("m_2 is the lighter element", "[derived]") {
    CHECK(lightest_mass_kg(paper_parameters().packing) == 0.0230);
    CHECK(lightest_mass_kg(PackingSettings{}) == 0.0);
}

TEST_CASE("dashpots are sqrt(2 m_2 k) for the paper's springs", "[derived]") {
    const Dashpots eta = dashpots(paper_parameters());
    // eta_n = sqrt(2 * 0.023 * 9.0e5)  = sqrt(41400) = 203.470 N s/m
    CHECK(eta.eta_n_Ns_per_m == Approx(203.470).epsilon(1e-5));
    // eta_t = sqrt(2 * 0.023 * 6.75e5) = sqrt(31050) = 176.210 N s/m
    CHECK(eta.eta_t_Ns_per_m == Approx(176.210).epsilon(1e-5));
    // eta_s = sqrt(2 * 0.023 * 9.0e4)  = sqrt(4140)  = 64.3428 N s/m
    CHECK(eta.eta_s_Ns_per_m == Approx(64.3428).epsilon(1e-5));
}

TEST_CASE("a given dashpot replaces the derived one, zero included", "[derived]") {
    Scenario s = paper_parameters();
    s.contact.eta_n_Ns_per_m = 150.0;
    s.contact.eta_s_Ns_per_m = 0.0;
    const Dashpots eta = dashpots(s);
    CHECK(eta.eta_n_Ns_per_m == 150.0);
    CHECK(eta.eta_t_Ns_per_m == Approx(176.210).epsilon(1e-5));  // still derived
    CHECK(eta.eta_s_Ns_per_m == 0.0);
}

TEST_CASE("time-step bounds for the paper's parameters", "[derived]") {
    Scenario s = paper_parameters();
    const TimeStepBounds b = time_step_bounds(s);
    // eq. 11: 0.465 * sqrt(0.023 / 9.0e5) = 0.465 * 1.59861e-4 = 7.4335e-5 s
    CHECK(b.eq11_s == Approx(7.4335e-5).epsilon(1e-4));
    // Spring bound: 2 / sqrt(2 z k / m) with z = 6, k = max(9e5, 6.75e5, 2 * 9e4) = 9e5:
    // 2 / sqrt(12 * 9e5 / 0.023) = 2 / 21669.4 = 9.2296e-5 s
    CHECK(b.spring_s == Approx(9.2296e-5).epsilon(1e-4));
    // Explicit dashpot: 2 m / (4 z eta_s) = 0.046 / (24 * 64.3428) = 0.046 / 1544.23 = 2.9788e-5 s
    CHECK(b.explicit_damping_s == Approx(2.9788e-5).epsilon(1e-4));

    SECTION("the implicit scheme is governed by eq. 11, which the paper's 4e-5 s respects") {
        CHECK(b.governing_s == b.eq11_s);
        CHECK(std::string(b.governing_name) == "eq. 11");
        CHECK(s.run.dt_s <= b.governing_s);
    }
    SECTION("the explicit scheme is governed by its dashpot, which 4e-5 s exceeds") {
        s.contact.damping = DampingScheme::explicit_paper;
        const TimeStepBounds e = time_step_bounds(s);
        CHECK(e.governing_s == e.explicit_damping_s);
        CHECK(s.run.dt_s > e.governing_s);
    }
    SECTION("without a tangential dashpot the explicit scheme has no damping bound") {
        s.contact.damping = DampingScheme::explicit_paper;
        s.contact.eta_s_Ns_per_m = 0.0;
        const TimeStepBounds e = time_step_bounds(s);
        CHECK(std::isinf(e.explicit_damping_s));
        CHECK(e.governing_s == e.eq11_s);
    }
}

TEST_CASE("the loader accepts the paper scenario under the default implicit scheme", "[derived][scenario]") {
    const Scenario s = load_scenario(kTwoShanks);
    CHECK(s.contact.damping == DampingScheme::implicit_per_disc);
    CHECK(s.run.dt_s == Approx(4.0e-5));
}

TEST_CASE("the loader refuses the paper scenario under the explicit scheme", "[derived][scenario]") {
    try {
        load_scenario(kTwoShanks, {"contact.damping=explicit"});
        FAIL("expected a ScenarioError");
    } catch (const ScenarioError& e) {
        REQUIRE(e.messages.size() == 1);
        const std::string& m = e.messages[0];
        // dt_s is in the file (its line), the scheme came from --set.
        CHECK_THAT(m, Catch::StartsWith(kTwoShanks.string() + ":"));
        CHECK_THAT(m, Catch::Contains("run.dt_s = 4e-5 s is above the stable bound 2.98e-05 s "
                                      "(explicit tangential dashpot (same-spin mode))"));
        CHECK_THAT(m, Catch::Contains("use contact.damping = \"implicit\""));
    }
}

TEST_CASE("the loader accepts the explicit scheme with a small enough step", "[derived][scenario]") {
    const Scenario s = load_scenario(kTwoShanks, {"contact.damping=explicit", "run.dt_s=2.5e-5"});
    CHECK(s.contact.damping == DampingScheme::explicit_paper);
    CHECK(s.run.dt_s == Approx(2.5e-5));
}
