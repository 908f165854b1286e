#pragma once
// What a Box2D fixture stands for, packed into its user data: a disc, a tool
// or a bin wall, and its index among those.
#include <box2d/box2d.h>

#include <cstddef>
#include <cstdint>

namespace soilbin::box2d {

enum class Part : std::uintptr_t { disc = 1, tool = 2, wall = 3 };

inline std::uintptr_t tag(Part part, std::size_t index) {
    return (static_cast<std::uintptr_t>(part) << 40) | static_cast<std::uintptr_t>(index);
}
inline Part part_of(b2Fixture* f) { return static_cast<Part>(f->GetUserData().pointer >> 40); }
inline std::size_t index_of(b2Fixture* f) { return f->GetUserData().pointer & ((std::uintptr_t{1} << 40) - 1); }

}  // namespace soilbin::box2d
