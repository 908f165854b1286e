// The per-disc implicit dashpot: exact for D = 0, and stable where the
// explicit update is not.
#include <catch2/catch.hpp>

#include "bonds/implicit_damping.hpp"
#include "bonds/pair_side_load.hpp"

using namespace soilbin;
using namespace soilbin::bonds;

namespace {
// A disc's load as add_pair_side sums it.
struct Sum {
    double fx_N = 0.0, fy_N = 0.0, torque_Nm = 0.0;
    DampingMatrix damping;
};
}  // namespace

TEST_CASE("without dashpots the increment is the explicit dt F / m", "[bonds][damping]") {
    const VelocityIncrement du = implicit_increment(0.023, 1.4e-7, DampingMatrix{}, 2.0, -3.0, 1e-4, 4e-5);
    CHECK(du.dvx_m_per_s == Approx(4e-5 * 2.0 / 0.023));
    CHECK(du.dvy_m_per_s == Approx(4e-5 * -3.0 / 0.023));
    CHECK(du.dw_rad_per_s == Approx(4e-5 * 1e-4 / 1.4e-7));
}

TEST_CASE("the solve satisfies (M + dt D) du = dt F", "[bonds][damping]") {
    // A contact along n = (0.6, 0.8) (t = (-0.8, 0.6)) as a pair's first disc,
    // lever +0.0035, and one with t = (1, 0), no normal dashpot, as the second, lever -0.004.
    Sum s;
    add_pair_side(s, 0.6, 0.8, 0.0, 0.0, 200.0, 64.0, 0.0035, false, true);
    add_pair_side(s, 0.0, -1.0, 0.0, 0.0, 0.0, 64.0, 0.004, true, true);
    const DampingMatrix& d = s.damping;
    CHECK(d.xx == Approx(200.0 * 0.36 + 64.0 * 0.64 + 64.0));
    CHECK(d.xy == Approx(200.0 * 0.48 - 64.0 * 0.48));
    CHECK(d.ww == Approx(64.0 * 0.0035 * 0.0035 + 64.0 * 0.004 * 0.004));
    CHECK(d.xw == Approx(64.0 * -0.8 * 0.0035 + 64.0 * 1.0 * -0.004));
    const double m = 0.023, inertia = 0.5 * m * 0.0035 * 0.0035, dt = 4e-5;
    const double fx = 1.5, fy = -0.7, tq = 2e-3;
    const VelocityIncrement du = implicit_increment(m, inertia, d, fx, fy, tq, dt);
    CHECK((m + dt * d.xx) * du.dvx_m_per_s + dt * d.xy * du.dvy_m_per_s + dt * d.xw * du.dw_rad_per_s ==
          Approx(dt * fx).epsilon(1e-12));
    CHECK(dt * d.xy * du.dvx_m_per_s + (m + dt * d.yy) * du.dvy_m_per_s + dt * d.yw * du.dw_rad_per_s ==
          Approx(dt * fy).epsilon(1e-12));
    CHECK(dt * d.xw * du.dvx_m_per_s + dt * d.yw * du.dvy_m_per_s + (inertia + dt * d.ww) * du.dw_rad_per_s ==
          Approx(dt * tq).epsilon(1e-12));
}

TEST_CASE("a spinning disc held by six dashpots decays in magnitude at the paper's dt", "[bonds][damping]") {
    // Six neighbours spinning with it (the same-spin mode): each contact's slip is
    // -2 w r, so the dashpot torque is -6 eta_s 2 w r r. Explicitly, w shrinks by
    // a factor 1 - dt 4 z eta_s / m = 1 - 4e-5 * 4 * 6 * 64.34 / 0.023 = -1.686:
    // it grows and flips sign. The implicit factor is (1 - a) / (1 + a) with
    // a = 12 dt eta_s / m = 1.343, i.e. -0.146: it may flip, but it shrinks.
    const double m = 0.023, r = 0.0035, inertia = 0.5 * m * r * r, dt = 4e-5, eta_s = 64.34;
    double w = 1.0;
    double w_explicit = 1.0;
    for (int step = 0; step < 10; ++step) {
        Sum s;  // six contacts with t = (1, 0) (n = (0, -1)), lever +r, no normal dashpot
        double torque = 0.0;
        for (int c = 0; c < 6; ++c) {
            add_pair_side(s, 0.0, -1.0, 0.0, 0.0, 0.0, eta_s, r, false, true);
            torque += r * eta_s * (-2.0 * w * r);  // neighbours spin with w too (explicit part)
        }
        // The neighbours' share (-w r of the slip) stays explicit; the disc's own
        // share is what D removes implicitly.
        const VelocityIncrement du = implicit_increment(m, inertia, s.damping, 0.0, 0.0, torque, dt);
        const double w_next = w + du.dw_rad_per_s;
        CHECK(std::fabs(w_next) <= std::fabs(w));
        w = w_next;
        w_explicit += dt * 6 * r * eta_s * (-2.0 * w_explicit * r) / inertia;
    }
    CHECK(std::fabs(w) < 1.0);
    CHECK(std::fabs(w_explicit) > 100.0);  // (1.686)^10 ~ 185: the explicit update diverges
}
