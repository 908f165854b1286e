#pragma once
// Verlet lists for the rigid surfaces: which discs may touch a wall or a tool
// (and which of a tool's pieces) before the next rebuild, so that a step tests
// only those. A disc stays within half a skin of where it was when the pair
// list was built (which rebuilds these too): the walls' margin of one skin
// covers that. A tool's list is also rebuilt on its own once the tool has
// moved more than a skin; a disc may then move up to a skin from where it was
// at that rebuild (half a skin back, half a skin on), so disc and tool close
// in by at most two skins, the tools' margin. (At exactly two skins a piece
// left out still fails Box::near's strict test within the contact test, so
// nothing is missed: tests/engines/reference/rigid_neighbours_test.cpp.)
#include <cstdint>
#include <vector>

#include "state/world.hpp"

namespace soilbin::reference {

class RigidNeighbours {
public:
    explicit RigidNeighbours(double skin_m) : skin_m_(skin_m) {}

    // Both lists from the current positions; the tangential history of every
    // disc left out is cleared (it cannot be touching).
    void rebuild(const BinSettings& bin, const Discs& discs, const std::vector<Tool>& tools,
                 std::vector<std::vector<double>>& wall_es_N, std::vector<std::vector<double>>& tool_es_N);
    void rebuild_tools(const Discs& discs, const std::vector<Tool>& tools, std::vector<std::vector<double>>& tool_es_N);
    bool tools_moved_too_far(const std::vector<Tool>& tools) const;

    bool near_wall(std::size_t k) const { return near_wall_[k] != 0; }
    // Position of disc k in tool t's list, or -1 if it cannot touch that tool.
    std::int32_t tool_slot(std::size_t t, std::size_t k) const { return tool_slot_[t][k]; }
    const std::vector<std::int32_t>& tool_discs(std::size_t t) const { return tool_discs_[t]; }
    // The pieces of tool t that the disc in its list at `slot` may touch: bit k
    // for piece k < 64 (tool_surface's maybe_near), found with the same margin.
    std::uint64_t tool_pieces(std::size_t t, std::int32_t slot) const {
        return tool_pieces_[t][static_cast<std::size_t>(slot)];
    }
    // Every disc that may touch a wall or a tool, in ascending order.
    const std::vector<std::int32_t>& near_any() const { return near_any_; }
    std::int64_t tool_builds() const { return tool_builds_; }

private:
    // A tool's pieces' bounding boxes (at its nominal position, m), side by side.
    struct PieceBoxes {
        std::vector<double> lo_x, lo_y, hi_x, hi_y;
        void assign(const Tool& tool);
        std::uint64_t near(Vec2 c, double reach_m, bool& any) const;
    };
    void find(const BinSettings* bin, const Discs& discs, const std::vector<Tool>& tools,
              std::vector<std::vector<double>>* wall_es_N, std::vector<std::vector<double>>& tool_es_N);

    double skin_m_;
    std::vector<std::uint8_t> near_wall_;
    std::vector<std::vector<std::int32_t>> tool_slot_, tool_discs_;
    std::vector<std::vector<std::uint64_t>> tool_pieces_;  // per tool, by slot
    std::vector<std::int32_t> near_any_;
    // A rebuild's scratch: per tool and disc, which pieces it may touch; per
    // tool, its box and its pieces'; per thread, what it keeps (then where it writes).
    std::vector<std::vector<std::uint64_t>> near_pieces_;
    std::vector<Box> wholes_;
    std::vector<PieceBoxes> boxes_;
    std::vector<std::size_t> counts_;
    std::vector<Vec2> tool_offset_at_build_m_;
    std::int64_t tool_builds_ = 0;
};

}  // namespace soilbin::reference
