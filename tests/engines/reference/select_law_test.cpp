// The kernel's branch-free law (engines/reference/select_law.hpp) must give
// the very numbers of the readable law (bonds/contact_law.hpp) in every case
// of eqs. 1-10: compression and tension, each failure mode, sliding and not,
// bonded and not, under both normal joints (a force held at Fig. 5's joint
// and one not). Held bit for bit, signs of zero included.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "engines/reference/select_law.hpp"
#include "scenario/derived.hpp"
#include "scenario/load_scenario.hpp"

using namespace soilbin;

namespace {
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

TEST_CASE("the branch-free law gives the readable law's numbers in every case", "[law][reference]") {
    const Scenario s = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/paper/two-curved-shanks.toml");
    const bonds::NormalJoints joints = GENERATE(bonds::NormalJoints::fig5, bonds::NormalJoints::linear);
    bonds::LawParams law = soil_law(s);
    law.joints = joints;
    const bool fig5 = joints == bonds::NormalJoints::fig5;
    const double dt = s.run.dt_s;
    const double sum_r = 0.0075;  // m, an 8 mm and a 7 mm disc
    const double tensile_limit_m = law.dc * sum_r;

    // Overlaps from well beyond the tensile limit (eq. 1) to deep compression;
    // springs and slips that stay inside eqs. 5, 6 and 10 and that break them;
    // normal speeds at which the dashpot outweighs the spring and does not.
    const double deltas[] = {
        -2.0 * tensile_limit_m, -1.0001 * tensile_limit_m, -0.5 * tensile_limit_m, -1e-9, -0.0, 0.0, 1e-9, 1e-5, 2e-4};
    const double cohesion_spring_m_per_s = law.cohesion_N / (law.ks_N_per_m * dt);
    const double slips[] = {
        0.0, 1e-3, -1e-3, 0.3 * cohesion_spring_m_per_s, -1.5 * cohesion_spring_m_per_s, 4.0 * cohesion_spring_m_per_s};
    const double springs[] = {0.0, -0.0, 0.4 * law.cohesion_N, -0.9 * law.cohesion_N, 3.0 * law.cohesion_N};
    const double normal_speeds[] = {0.0, 0.05, -0.2};

    int cases = 0, failures_seen[bonds::kFailureModeCount] = {}, sliding_seen = 0;
    // Forces the joint holds at 0 (f_n = 0 with no dashpot while the pair acts):
    // a bond's compression branch, its tension branch, an unbonded contact.
    int held_bond_compression = 0, held_bond_tension = 0, held_contact = 0;
    for (const double delta : deltas)
        for (const double vt : slips)
            for (const double es0 : springs)
                for (const double vn : normal_speeds)
                    for (const bool bonded : {true, false}) {
                        const bonds::PairKinematics k{delta, sum_r, vn, vt};
                        double es = es0;
                        bool intact = bonded;
                        const bonds::PairForce want = bonds::pair_force(law, k, dt, es, intact);
                        const reference::SelectedForce got =
                            reference::select_pair_force(law, delta, sum_r, vn, vt, dt, es0, bonded);
                        INFO("joints " << (fig5 ? "fig5" : "linear") << " delta " << delta << " vt " << vt << " es "
                                       << es0 << " vn " << vn << " bonded " << bonded);
                        CHECK(same_bits(got.fn_N, want.fn_N));
                        CHECK(same_bits(got.fs_N, want.fs_N));
                        CHECK(same_bits(got.cn_Ns_per_m, want.cn_Ns_per_m));
                        CHECK(same_bits(got.cs_Ns_per_m, want.cs_Ns_per_m));
                        CHECK(same_bits(got.es_N, es));
                        CHECK(got.failed == static_cast<std::int64_t>(want.failed));
                        ++cases;
                        ++failures_seen[static_cast<int>(want.failed)];
                        if (!bonded && delta > 0.0 && want.cs_Ns_per_m == 0.0) ++sliding_seen;
                        const bool acts = bonded ? want.failed == bonds::FailureMode::none ||
                                                       want.failed == bonds::FailureMode::shear_compression
                                                 : delta > 0.0;
                        if (acts && want.fn_N == 0.0 && want.cn_Ns_per_m == 0.0) {
                            if (!bonded)
                                ++held_contact;
                            else if (delta > 0.0)
                                ++held_bond_compression;
                            else
                                ++held_bond_tension;
                        }
                    }
    // The grid reaches every branch of the readable law.
    CHECK(cases == 9 * 6 * 5 * 3 * 2);
    for (int mode = 0; mode < bonds::kFailureModeCount; ++mode) CHECK(failures_seen[mode] > 0);
    CHECK(sliding_seen > 0);
    // Fig. 5's joints hold forces in each branch; the linear law never does.
    if (fig5) {
        CHECK(held_bond_compression > 0);
        CHECK(held_bond_tension > 0);
        CHECK(held_contact > 0);
    } else {
        CHECK(held_bond_compression + held_bond_tension + held_contact == 0);
    }
}
