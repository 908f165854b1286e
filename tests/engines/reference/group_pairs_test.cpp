// The group kernel evaluates every pair twice, once from each of its discs,
// and sums each disc's pairs into that disc alone. That gives the bits of the
// plain pair loop (bonds::pair_force through add_pair_load, pairs in list
// order) only if the law seen from the second disc gives the very numbers of
// the first, turned round. Held here bit for bit on a jostled, partly bonded
// bed, over a step in which bonds break in tension and in shear.
#include <catch2/catch.hpp>

#include <cstring>

#include "engines/common/disc_loads.hpp"
#include "engines/reference/group_pairs.hpp"
#include "scenario/derived.hpp"
#include "scenario/load_scenario.hpp"

using namespace soilbin;
using namespace soilbin::reference;

namespace {
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Lcg {
    std::uint64_t state;
    double uniform() {  // [0, 1)
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) * 0x1.0p-53;
    }
    double between(double lo, double hi) { return lo + (hi - lo) * uniform(); }
};

// Rows of 8 and 7 mm discs a little closer and a little further than touching,
// moving and spinning at random.
Discs jostled_bed(Lcg& rng) {
    Discs d;
    for (int row = 0; row < 9; ++row)
        for (int col = 0; col < 13; ++col) {
            const double r = rng.uniform() < 0.5 ? 0.004 : 0.0035;
            d.add({0.0075 * col + 0.00375 * (row % 2) + rng.between(-4e-4, 4e-4),
                   0.0065 * row + rng.between(-4e-4, 4e-4)},
                  r, 0.02, 0);
            const std::size_t k = d.size() - 1;
            d.vx_m_per_s[k] = rng.between(-0.3, 0.3);
            d.vy_m_per_s[k] = rng.between(-0.3, 0.3);
            d.w_rad_per_s[k] = rng.between(-40.0, 40.0);
        }
    return d;
}
}  // namespace

TEST_CASE("a group's sums have the plain pair loop's bits, from both discs of every pair", "[reference][law]") {
    const Scenario s =
        load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/paper/two-curved-shanks.toml");
    const bonds::LawParams law = soil_law(s);
    const double dt = s.run.dt_s;
    Lcg rng{3};
    const Discs d = jostled_bed(rng);  // 117 discs: seven groups and a part
    NeighbourList list(0.002);
    list.update(d, true);
    std::vector<std::int32_t> intact(list.pairs().size());
    for (std::size_t p = 0; p < list.pairs().size(); ++p) {
        intact[p] = rng.uniform() < 0.7;
        list.springs_N()[p] = rng.between(-1.2, 1.2) * law.cohesion_N;  // some beyond eqs. 5 and 6
    }

    for (const bool implicit : {true, false}) {
        DiscNeighbours view;
        view.build(list, intact, d);

        // The plain loop: each pair once, in list order, into both its discs.
        std::vector<LoadSum> expected(d.size());
        std::vector<double> springs = list.springs_N();
        std::vector<int> broken_from_plain(list.pairs().size(), 0);
        std::size_t touching_plain = 0;
        for (std::size_t p = 0; p < list.pairs().size(); ++p) {
            const PairEntry& pair = list.pairs()[p];
            bool still = intact[p] != 0;
            ContactOutcome c;
            if (!evaluate_disc_pair(law, d, pair.i, pair.j, still, springs[p], dt, c)) continue;
            broken_from_plain[p] = static_cast<int>(c.force.failed);
            touching_plain += c.touching;
            add_pair_load(expected[pair.i], expected[pair.j], implicit, c, d.r_m[pair.i], d.r_m[pair.j]);
        }

        std::vector<EntryFailure> failures;
        std::size_t touching = 0;
        for (std::size_t g = 0; g < view.groups(); ++g) {
            LaneDiscs own;
            LaneSums sums{};
            const std::size_t k0 = g * kLanes;
            for (std::size_t l = 0; l < kLanes; ++l) {
                const std::size_t k = std::min(k0 + l, d.size() - 1);
                own.x[l] = d.x_m[k], own.y[l] = d.y_m[k], own.vx[l] = d.vx_m_per_s[k];
                own.vy[l] = d.vy_m_per_s[k], own.w[l] = d.w_rad_per_s[k], own.r[l] = d.r_m[k];
            }
            touching += add_group_pairs(law, dt, implicit, d, view, g, own, sums, failures);
            for (std::size_t l = 0; l < kLanes && k0 + l < d.size(); ++l) {
                const LoadSum& e = expected[k0 + l];
                INFO("disc " << k0 + l << (implicit ? ", implicit" : ", explicit"));
                CHECK(same_bits(sums.fx[l], e.fx_N));
                CHECK(same_bits(sums.fy[l], e.fy_N));
                CHECK(same_bits(sums.torque[l], e.torque_Nm));
                CHECK(same_bits(sums.xx[l], e.damping.xx));
                CHECK(same_bits(sums.xy[l], e.damping.xy));
                CHECK(same_bits(sums.yy[l], e.damping.yy));
                CHECK(same_bits(sums.xw[l], e.damping.xw));
                CHECK(same_bits(sums.yw[l], e.damping.yw));
                CHECK(same_bits(sums.ww[l], e.damping.ww));
            }
        }
        CHECK(touching == touching_plain);
        // Both copies of every spring advanced to the plain loop's value, and
        // each failure was reported once, from the pair's first disc.
        std::vector<int> broken(list.pairs().size(), 0);
        for (const EntryFailure& f : failures) {
            CHECK(view.role()[f.entry] == DiscNeighbours::kFirst);
            broken[static_cast<std::size_t>(view.pair()[f.entry])] += f.mode;
        }
        CHECK(broken == broken_from_plain);
        int tensile = 0, shear = 0;
        for (const int mode : broken) {
            tensile += mode == static_cast<int>(bonds::FailureMode::tensile);
            shear += mode == static_cast<int>(bonds::FailureMode::shear_compression) ||
                     mode == static_cast<int>(bonds::FailureMode::shear_tension);
        }
        CHECK(tensile > 0);
        CHECK(shear > 0);
        for (std::size_t e = 0; e < view.first_entry(view.groups()); ++e) {
            if (view.role()[e] == DiscNeighbours::kPadding) continue;
            const auto p = static_cast<std::size_t>(view.pair()[e]);
            CHECK(same_bits(view.springs_N()[e], springs[p]));
            CHECK(view.intact()[e] == (intact[p] != 0 && broken[p] == 0 ? 1 : 0));
        }
    }
}
