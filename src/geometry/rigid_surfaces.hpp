#pragma once
// Where a disc meets the rigid parts of the bin: the three walls and the tools.
// Geometry only; the forces come from the law in bonds/.
#include <array>
#include <cstdint>
#include <optional>

#include "geometry/convex_polygon.hpp"
#include "state/world.hpp"

namespace soilbin {

enum class Wall : int { left = 0, right = 1, bottom = 2 };
inline constexpr int kWallCount = 3;

// The signed distance from a disc centre to each wall and the normal towards it.
std::array<SurfaceContact, kWallCount> wall_surfaces(const BinSettings& bin, Vec2 centre_m);

// A disc touching several convex pieces of one tool gets one contact: with the
// piece it overlaps most. Empty if it overlaps none. `maybe_near` has bit k
// set for each piece k < 64 that may touch the disc (a Verlet list's; the
// others are not tried); pieces from 64 on are always tried.
std::optional<SurfaceContact> tool_surface(const Tool& tool, Vec2 centre_m, double radius_m,
                                           std::uint64_t maybe_near = ~std::uint64_t{0});

// The tool's bounding box at its current pose.
Box tool_box(const Tool& tool);

}  // namespace soilbin
