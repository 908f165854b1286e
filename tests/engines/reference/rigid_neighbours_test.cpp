// The rigid surfaces' Verlet lists (engines/reference/rigid_neighbours.hpp)
// may leave a disc or a tool piece out only where it cannot touch before the
// next rebuild: a disc stays within half a skin of where it was at the pair
// list's build, so within a skin of where it was when a tool's list was
// rebuilt on its own; the tool moves at most a skin between its lists.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <random>

#include <omp.h>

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
    CHECK(touching > 1000);                // the comparison saw contacts
    CHECK(with_few_pieces > 10 * listed);  // and most listed discs try only a few of the 17 pieces
}

TEST_CASE("The rigid lists hold exactly the discs near each surface, in disc order, on any number of threads") {
    const Scenario scenario =
        load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/paper/two-curved-shanks.toml");
    std::vector<Tool> tools = tools_at_start(scenario);
    tools.back().offset_m = {0.002, -0.001};  // a tool away from its nominal place
    // Discs over the whole bin, walls and both tools included.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> x(-0.81, 0.81), y(-0.41, 0.02), r(0.0035, 0.004);
    Discs d;
    for (int k = 0; k < 6000; ++k) {
        d.x_m.push_back(x(rng));
        d.y_m.push_back(y(rng));
        d.r_m.push_back(r(rng));
    }
    // What each list should hold, disc by disc (rigid_neighbours.hpp's margins: a skin, two for tools).
    std::vector<std::uint8_t> expected_wall(d.size());
    std::vector<std::vector<std::uint64_t>> expected_pieces(tools.size(), std::vector<std::uint64_t>(d.size(), 0));
    std::vector<std::int32_t> expected_any;
    for (std::size_t k = 0; k < d.size(); ++k) {
        const auto walls = wall_surfaces(scenario.bin, d.position(k));
        for (const SurfaceContact& w : walls) expected_wall[k] |= w.gap_m < d.r_m[k] + kSkin_m;
        bool any = expected_wall[k] != 0;
        for (std::size_t t = 0; t < tools.size(); ++t) {
            const double reach_m = d.r_m[k] + 2.0 * kSkin_m;
            if (!tool_box(tools[t]).near(d.position(k), reach_m)) continue;
            for (std::size_t p = 0; p < tools[t].piece_boxes_m.size(); ++p)
                if (tools[t].piece_boxes_m[p].near(d.position(k) - tools[t].offset_m, reach_m))
                    expected_pieces[t][k] |= std::uint64_t{1} << p;
            any = any || expected_pieces[t][k] != 0;
        }
        if (any) expected_any.push_back(static_cast<std::int32_t>(k));
    }
    REQUIRE(std::count(expected_wall.begin(), expected_wall.end(), 1) > 50);
    REQUIRE(expected_any.size() > 500);

    const int threads_before = omp_get_max_threads();
    for (const int threads : {1, 2, 3}) {
        omp_set_num_threads(threads);
        INFO(threads << " threads");
        std::vector<std::vector<double>> wall_es(kWallCount, std::vector<double>(d.size(), 1.0));
        std::vector<std::vector<double>> tool_es(tools.size(), std::vector<double>(d.size(), 1.0));
        reference::RigidNeighbours rigid(kSkin_m);
        rigid.rebuild(scenario.bin, d, tools, wall_es, tool_es);
        CHECK(rigid.near_any() == expected_any);
        for (std::size_t k = 0; k < d.size(); ++k) {
            CHECK(rigid.near_wall(k) == (expected_wall[k] != 0));
            CHECK((wall_es[0][k] == 1.0) == (expected_wall[k] != 0));  // a disc left out forgets its history
        }
        for (std::size_t t = 0; t < tools.size(); ++t) {
            std::vector<std::int32_t> listed;
            for (std::size_t k = 0; k < d.size(); ++k) {
                const std::int32_t slot = rigid.tool_slot(t, k);
                CHECK((slot >= 0) == (expected_pieces[t][k] != 0));
                CHECK((tool_es[t][k] == 1.0) == (slot >= 0));
                if (slot < 0) continue;
                CHECK(slot == static_cast<std::int32_t>(listed.size()));
                CHECK(rigid.tool_pieces(t, slot) == expected_pieces[t][k]);
                listed.push_back(static_cast<std::int32_t>(k));
            }
            CHECK(rigid.tool_discs(t) == listed);
        }
    }
    omp_set_num_threads(threads_before);
}
