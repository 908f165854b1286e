// The restitution of a 7 mm disc dropped on the floor at 0.5 m/s, against the
// time step, for both normal joints, beside the integrated values
// (docs/convergence.md): exp(-pi / 2) with Fig. 5's joints, where the force
// lets go once it would pull, and exp(-pi) with the linear dashpot, both at
// Table 2's eta = sqrt(2 m_2 k_np). Prints a table; not a test.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "compare/rebound.hpp"
#include "support/paper_soil.hpp"

using namespace soilbin;

int main() {
    std::printf(
        "| joints | integrated | dt = 4e-5 s | 2e-5 s | 1e-5 s | 5e-6 s | 1e-6 s |\n|---|---|---|---|---|---|---|\n");
    for (const bonds::NormalJoints joints : {bonds::NormalJoints::fig5, bonds::NormalJoints::linear}) {
        const bool fig5 = joints == bonds::NormalJoints::fig5;
        std::printf("| %s | %.4f |", fig5 ? "fig5" : "linear", std::exp(-std::numbers::pi / (fig5 ? 2.0 : 1.0)));
        for (const double dt_s : {4e-5, 2e-5, 1e-5, 5e-6, 1e-6}) {
            Scenario s = testing::paper_soil_scenario();  // the smallest disc: 7 mm
            s.contact.joints = joints;
            s.run.dt_s = dt_s;
            std::printf(" %.4f |", rebound_restitution(s, "reference"));
        }
        std::printf("\n");
    }
}
