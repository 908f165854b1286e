// The rigid surfaces' Verlet lists (engines/reference/rigid_neighbours.hpp)
// may leave a disc or a tool piece out only where it cannot touch before the
// next rebuild: a disc stays within half a skin of where it was at the pair
// list's build, so within a skin of where it was when a tool's list was
// rebuilt on its own; the tool moves at most a skin between its lists.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <numbers>
#include <random>

#include "engines/reference/rigid_neighbours.hpp"
#include "geometry/rigid_surfaces.hpp"
#include "scenario/load_scenario.hpp"

using namespace soilbin;

namespace {

constexpr double kSkin_m = 0.0035;  // the paper bed's: half the smallest diameter

// Discs of 3.5-4 mm radius strewn over the left shank's corner of the paper
// bin, the arc and the straight piece above it (17 pieces).
Discs strewn_discs(std::mt19937& rng) {
    std::uniform_real_distribution<double> x(-0.76, -0.36), y(-0.34, 0.02), r(0.0035, 0.004);
    Discs d;
    for (int k = 0; k < 4000; ++k) {
        d.x_m.push_back(x(rng));
        d.y_m.push_back(y(rng));
        d.r_m.push_back(r(rng));
    }
    return d;
}

// A step of at most `length_m` in a random direction.
Vec2 random_step(std::mt19937& rng, double length_m) {
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), share(0.0, 1.0);
    const double a = angle(rng), l = length_m * share(rng);
    return {l * std::cos(a), l * std::sin(a)};
}

constexpr double kAlmost = 0.999;  // of the largest move allowed

}  // namespace

TEST_CASE("A tool's list keeps every disc, and every piece of the disc's, that can touch before a rebuild") {
    const Scenario scenario =
        load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/paper/two-curved-shanks.toml");
    std::vector<Tool> tools = tools_at_start(scenario);
    REQUIRE(tools.front().settings.pieces.size() > 8);
    REQUIRE(tools.front().piece_boxes_m.size() == tools.front().settings.pieces.size());
    std::mt19937 rng(7);
    Discs d = strewn_discs(rng);
    std::vector<std::vector<double>> wall_es(kWallCount, std::vector<double>(d.size(), 0.0));
    std::vector<std::vector<double>> tool_es(tools.size(), std::vector<double>(d.size(), 0.0));
    reference::RigidNeighbours rigid(kSkin_m);
    rigid.rebuild(scenario.bin, d, tools, wall_es, tool_es);
    const std::size_t listed = rigid.tool_discs(0).size();
    REQUIRE(listed > 100);

    std::size_t touching = 0, with_few_pieces = 0;
    // First the worst cases: the tool and every disc each almost a skin towards
    // each other, along each axis; then random moves of up to that.
    const Vec2 axes[] = {{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}};
    for (int trial = 0; trial < 20; ++trial) {
        const bool worst = trial < 4;
        const Vec2 tool_step = worst ? kAlmost * kSkin_m * axes[trial] : random_step(rng, kAlmost * kSkin_m);
        Tool tool = tools.front();
        tool.offset_m = tools.front().offset_m + tool_step;
        for (std::size_t k = 0; k < d.size(); ++k) {
            const Vec2 c = d.position(k) + (worst ? -1.0 * tool_step : random_step(rng, kAlmost * kSkin_m));
            const std::optional<SurfaceContact> all = tool_surface(tool, c, d.r_m[k]);
            const std::int32_t slot = rigid.tool_slot(0, k);
            if (slot < 0) {
                INFO("disc " << k << " left out of the list");
                CHECK_FALSE(all.has_value());
                continue;
            }
            const std::uint64_t pieces = rigid.tool_pieces(0, slot);
            with_few_pieces += std::popcount(pieces) <= 4;
            const std::optional<SurfaceContact> listed_pieces = tool_surface(tool, c, d.r_m[k], pieces);
            INFO("disc " << k << " at slot " << slot);
            REQUIRE(all.has_value() == listed_pieces.has_value());
            if (!all) continue;
            ++touching;
            CHECK(all->gap_m == listed_pieces->gap_m);
            CHECK(all->n.x == listed_pieces->n.x);
            CHECK(all->n.y == listed_pieces->n.y);
        }
    }
    CHECK(touching > 1000);                   // the comparison saw contacts
    CHECK(with_few_pieces > 10 * listed);     // and most listed discs try only a few of the 17 pieces
}
