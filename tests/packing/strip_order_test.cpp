// A generated bed is numbered strip by strip (packing/strip_order.hpp), so
// that a disc's neighbours are close to it in number. The numbering must move
// each disc's numbers together, bring neighbours within about one strip's
// count of discs, and change nothing of the physics but the last bits.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <tuple>
#include <utility>

#include "engines/reference/neighbour_list.hpp"
#include "engines/reference/reference_engine.hpp"
#include "observers/progress.hpp"
#include "packing/packing.hpp"
#include "packing/strip_order.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/prepare_packing.hpp"
#include "support/paper_soil.hpp"

using namespace soilbin;

namespace {

// The paper's bin, filled with the paper scenarios' mix.
Scenario paper_bin_lattice() { return testing::lattice_scenario(1.60, 0.40, 0.40, {0.05, 0.95}); }

using DiscValues = std::tuple<double, double, double, double, double, double, double, double, double, double, double,
                              double, int, int>;

std::vector<DiscValues> values_of(const Discs& d) {
    std::vector<DiscValues> v;
    for (std::size_t k = 0; k < d.size(); ++k)
        v.emplace_back(d.x_m[k], d.y_m[k], d.vx_m_per_s[k], d.vy_m_per_s[k], d.w_rad_per_s[k], d.angle_rad[k], d.r_m[k],
                       d.m_kg[k], d.inertia_kgm2[k], d.fx_N[k], d.fy_N[k], d.torque_Nm[k], d.type[k], d.prescribed[k]);
    return v;
}

// The largest j - i over the pairs of discs closer than the skin.
std::size_t largest_span(const Discs& d) {
    reference::NeighbourList list(0.0035);
    list.update(d, true);
    return list.max_span();
}

}  // namespace

TEST_CASE("strip order moves each disc's numbers together: strips left to right, each from the floor up", "[packing]") {
    Scenario s = paper_bin_lattice();
    s.bin.width_m = 0.30;
    Discs d = lattice_packing(s);
    for (std::size_t k = 0; k < d.size(); ++k) {  // every field different from disc to disc
        const double a = static_cast<double>(k);
        d.vx_m_per_s[k] = 0.001 * a, d.vy_m_per_s[k] = -0.002 * a, d.w_rad_per_s[k] = -a;
        d.angle_rad[k] = a;  // also the disc's number before
        d.m_kg[k] += 1e-9 * a, d.inertia_kgm2[k] += 1e-12 * a;
        d.fx_N[k] = 3.0 * a, d.fy_N[k] = -5.0 * a, d.torque_Nm[k] = 7.0 * a;
        d.prescribed[k] = k % 7 == 0;
    }
    std::vector<DiscValues> before = values_of(d);
    const double width_m = strip_width_m(d);
    CHECK(width_m == Approx(3 * 0.008));  // three of the largest diameter
    order_in_strips(d, width_m);
    std::vector<DiscValues> after = values_of(d);
    CHECK_FALSE(after == before);
    std::sort(before.begin(), before.end());
    std::sort(after.begin(), after.end());
    CHECK(after == before);  // the same discs, each whole

    const double left_m = *std::min_element(d.x_m.begin(), d.x_m.end());
    const auto strip = [&](std::size_t k) { return std::floor((d.x_m[k] - left_m) / width_m); };
    for (std::size_t k = 0; k + 1 < d.size(); ++k) {
        INFO("disc " << k);
        REQUIRE(strip(k) <= strip(k + 1));
        if (strip(k) == strip(k + 1)) REQUIRE(d.y_m[k] <= d.y_m[k + 1]);
        if (strip(k) == strip(k + 1) && d.y_m[k] == d.y_m[k + 1]) REQUIRE(d.angle_rad[k] < d.angle_rad[k + 1]);
    }
}

TEST_CASE(
    "numbered strip by strip, the paper bin's neighbours are within a strip's count of discs, whatever "
    "the order before",
    "[packing]") {
    Discs d = lattice_packing(paper_bin_lattice());
    REQUIRE(d.size() > 10000);
    std::vector<std::size_t> order(d.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::shuffle(order.begin(), order.end(), std::mt19937(11));
    d.reorder(order);
    const std::size_t shuffled = largest_span(d);
    order_in_strips(d, strip_width_m(d));
    const std::size_t by_strips = largest_span(d);
    // A strip 2.4 cm wide and 40 cm deep holds about 3 x 58 lattice sites.
    const double per_strip = 0.024 / 0.008 * 0.40 / (0.008 * std::sqrt(3.0) / 2.0);
    INFO("span shuffled " << shuffled << ", by strips " << by_strips << ", a strip's sites " << per_strip);
    CHECK(by_strips <= 1.5 * per_strip);
    CHECK(shuffled > d.size() / 2);
}

TEST_CASE("renumbering a bonded bed changes only the last bits of a run", "[packing][reference]") {
    const Scenario s = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/small-bin.toml");
    Progress quiet(false);
    const World bed = prepare_packing(s, quiet).world;
    REQUIRE(bed.bonds.size() > 1000);

    // The same bed in a random order, its bonds renumbered with it.
    const std::size_t n = bed.discs.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::shuffle(order.begin(), order.end(), std::mt19937(7));
    std::vector<std::int32_t> now(n);
    for (std::size_t k = 0; k < n; ++k) now[order[k]] = static_cast<std::int32_t>(k);
    World shuffled = bed;
    shuffled.discs.reorder(order);
    shuffled.bonds = bonds::BondTable{};
    for (std::size_t b = 0; b < bed.bonds.size(); ++b) {
        const std::int32_t i = now[static_cast<std::size_t>(bed.bonds.first(static_cast<std::int32_t>(b)))];
        const std::int32_t j = now[static_cast<std::size_t>(bed.bonds.second(static_cast<std::int32_t>(b)))];
        // e_s is the same seen from either disc (the tangent and the slip both turn over).
        shuffled.bonds.install(std::min(i, j), std::max(i, j), bed.bonds.shear_spring_N(static_cast<std::int32_t>(b)));
    }

    reference::ReferenceEngine a(s, bed), b(s, shuffled);
    for (int k = 0; k < 400; ++k) a.step(), b.step();  // the shank moves 1.6 mm
    const Discs &da = a.world().discs, &db = b.world().discs;
    double worst_m = 0.0;
    bool same_bits = true;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t m = static_cast<std::size_t>(now[k]);
        worst_m = std::max({worst_m, std::fabs(da.x_m[k] - db.x_m[m]), std::fabs(da.y_m[k] - db.y_m[m])});
        same_bits = same_bits && da.x_m[k] == db.x_m[m] && da.y_m[k] == db.y_m[m];
    }
    CHECK(worst_m < 1e-12);
    CHECK_FALSE(same_bits);  // the order of each disc's sum did change, or this test shows nothing
    CHECK(a.world().bonds.broken_total() == b.world().bonds.broken_total());
    CHECK(a.world().tools[0].force_N.x == Approx(b.world().tools[0].force_N.x).epsilon(1e-9));
}
