#include "engines/reference/rigid_neighbours.hpp"

#include "geometry/rigid_surfaces.hpp"

namespace soilbin::reference {

void RigidNeighbours::rebuild(const BinSettings& bin, const Discs& d, const std::vector<Tool>& tools,
                              std::vector<std::vector<double>>& wall_es_N,
                              std::vector<std::vector<double>>& tool_es_N) {
    near_wall_.assign(d.size(), 0);
    const auto n = static_cast<std::ptrdiff_t>(d.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const auto walls = wall_surfaces(bin, d.position(k));
        for (int w = 0; w < kWallCount; ++w)
            if (walls[w].gap_m < d.r_m[k] + skin_m_) near_wall_[k] = 1;
        if (!near_wall_[k])
            for (int w = 0; w < kWallCount; ++w) wall_es_N[w][k] = 0.0;
    }
    rebuild_tools(d, tools, tool_es_N);
}

void RigidNeighbours::rebuild_tools(const Discs& d, const std::vector<Tool>& tools,
                                    std::vector<std::vector<double>>& tool_es_N) {
    ++tool_builds_;
    const double margin_m = 2.0 * skin_m_;
    // Refilled in place: a rebuild allocates nothing once the sizes settle.
    tool_slot_.resize(tools.size());
    tool_discs_.resize(tools.size());
    tool_pieces_.resize(tools.size());
    for (std::size_t t = 0; t < tools.size(); ++t) {
        tool_slot_[t].assign(d.size(), -1);
        tool_discs_[t].clear();
        tool_pieces_[t].clear();
    }
    tool_offset_at_build_m_.resize(tools.size());
    for (std::size_t t = 0; t < tools.size(); ++t) {
        const Tool& tool = tools[t];
        tool_offset_at_build_m_[t] = tool.offset_m;
        const Box whole = tool_box(tool);
        // Each disc's test on its own, several threads at once; then the list in disc order.
        near_.resize(d.size());
        near_pieces_.resize(d.size());
        const auto n = static_cast<std::ptrdiff_t>(d.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            const auto k = static_cast<std::size_t>(i);
            const Vec2 c = d.position(k);
            const double reach_m = d.r_m[k] + margin_m;
            bool near = whole.near(c, reach_m);
            std::uint64_t pieces = ~std::uint64_t{0};  // without the pieces' boxes, every piece
            if (near && tool.piece_boxes_m.size() == tool.settings.pieces.size()) {
                near = false;
                pieces = 0;
                for (std::size_t p = 0; p < tool.piece_boxes_m.size(); ++p) {
                    if (!tool.piece_boxes_m[p].near(c - tool.offset_m, reach_m)) continue;
                    near = true;
                    if (p < 64) pieces |= std::uint64_t{1} << p;
                }
            }
            near_[k] = near;
            near_pieces_[k] = pieces;
            if (!near) tool_es_N[t][k] = 0.0;
        }
        for (std::size_t k = 0; k < d.size(); ++k) {
            if (!near_[k]) continue;
            tool_slot_[t][k] = static_cast<std::int32_t>(tool_discs_[t].size());
            tool_discs_[t].push_back(static_cast<std::int32_t>(k));
            tool_pieces_[t].push_back(near_pieces_[k]);
        }
    }
    find_near_any();
}

void RigidNeighbours::find_near_any() {
    near_any_.clear();
    for (std::size_t k = 0; k < near_wall_.size(); ++k) {
        bool near = near_wall_[k] != 0;
        for (const auto& slots : tool_slot_) near = near || slots[k] >= 0;
        if (near) near_any_.push_back(static_cast<std::int32_t>(k));
    }
}

bool RigidNeighbours::tools_moved_too_far(const std::vector<Tool>& tools) const {
    if (tools.size() != tool_offset_at_build_m_.size()) return true;
    for (std::size_t t = 0; t < tools.size(); ++t) {
        const Vec2 moved = tools[t].offset_m - tool_offset_at_build_m_[t];
        if (dot(moved, moved) > skin_m_ * skin_m_) return true;
    }
    return false;
}

}  // namespace soilbin::reference
