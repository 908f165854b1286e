#include "engines/reference/rigid_neighbours.hpp"

#include <algorithm>

#include <omp.h>

#include "geometry/rigid_surfaces.hpp"

namespace soilbin::reference {

void RigidNeighbours::rebuild(const BinSettings& bin, const Discs& d, const std::vector<Tool>& tools,
                              std::vector<std::vector<double>>& wall_es_N,
                              std::vector<std::vector<double>>& tool_es_N) {
    find(&bin, d, tools, &wall_es_N, tool_es_N);
}

void RigidNeighbours::rebuild_tools(const Discs& d, const std::vector<Tool>& tools,
                                    std::vector<std::vector<double>>& tool_es_N) {
    find(nullptr, d, tools, nullptr, tool_es_N);
}

void RigidNeighbours::PieceBoxes::assign(const Tool& tool) {
    const std::size_t n = tool.piece_boxes_m.size();
    for (auto* v : {&lo_x, &lo_y, &hi_x, &hi_y}) v->resize(n);
    for (std::size_t p = 0; p < n; ++p) {
        const Box& b = tool.piece_boxes_m[p];
        lo_x[p] = b.lo.x, lo_y[p] = b.lo.y, hi_x[p] = b.hi.x, hi_y[p] = b.hi.y;
    }
}

// The pieces that c is within reach_m of (Box::near's test; bit p for piece
// p < 64), and in `any` whether it is within reach of any piece at all, the
// pieces from 64 on included.
std::uint64_t RigidNeighbours::PieceBoxes::near(Vec2 c, double reach_m, bool& any) const {
    const std::size_t n = lo_x.size(), boxed = std::min<std::size_t>(n, 64);
    const double *lx = lo_x.data(), *ly = lo_y.data(), *hx = hi_x.data(), *hy = hi_y.data();
    std::uint64_t pieces = 0;
#pragma omp simd reduction(| : pieces)
    for (std::size_t p = 0; p < boxed; ++p) {
        const bool inside =
            (c.x > lx[p] - reach_m) & (c.x < hx[p] + reach_m) & (c.y > ly[p] - reach_m) & (c.y < hy[p] + reach_m);
        pieces |= static_cast<std::uint64_t>(inside) << p;
    }
    any = pieces != 0;
    for (std::size_t p = boxed; p < n && !any; ++p)
        any = c.x > lx[p] - reach_m && c.x < hx[p] + reach_m && c.y > ly[p] - reach_m && c.y < hy[p] + reach_m;
    return pieces;
}

// Both lists (the walls' only where `bin` is given) in one parallel region:
// each thread tests a range of discs and counts what it keeps, then, after
// the earlier threads' counts, writes its discs into the lists in disc order.
void RigidNeighbours::find(const BinSettings* bin, const Discs& d, const std::vector<Tool>& tools,
                           std::vector<std::vector<double>>* wall_es_N, std::vector<std::vector<double>>& tool_es_N) {
    ++tool_builds_;
    const std::size_t n = d.size(), tool_count = tools.size();
    const double margin_m = 2.0 * skin_m_;
    if (bin)
        near_wall_.resize(n);  // every disc's flag is written below
    else if (near_wall_.size() != n)
        near_wall_.assign(n, 0);
    // Refilled in place: a rebuild allocates nothing once the sizes settle.
    for (auto* v : {&tool_slot_, &tool_discs_}) v->resize(tool_count);
    tool_pieces_.resize(tool_count);
    near_pieces_.resize(tool_count);
    boxes_.resize(tool_count);
    tool_offset_at_build_m_.resize(tool_count);
    wholes_.resize(tool_count);
    for (std::size_t t = 0; t < tool_count; ++t) {
        tool_slot_[t].resize(n);
        near_pieces_[t].resize(n);
        boxes_[t].assign(tools[t]);
        tool_offset_at_build_m_[t] = tools[t].offset_m;
        wholes_[t] = tool_box(tools[t]);
    }
    // Per thread, a row of counts: each tool's discs, then the discs near
    // anything; rows a cache line apart whatever the vector's alignment, as
    // the threads count all the while.
    const std::size_t counted = tool_count + 1, stride = (counted + 7) / 8 * 8 + 8;
#pragma omp parallel
    {
        const auto threads = static_cast<std::size_t>(omp_get_num_threads());
        const auto thread = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t first = n * thread / threads, end = n * (thread + 1) / threads;
#pragma omp single
        counts_.assign((threads + 1) * stride, 0);
        std::size_t* mine = counts_.data() + (thread + 1) * stride;
        for (std::size_t k = first; k < end; ++k) {
            const Vec2 c = d.position(k);
            if (bin) {
                const auto walls = wall_surfaces(*bin, c);
                bool near = false;
                for (int w = 0; w < kWallCount; ++w) near = near || walls[w].gap_m < d.r_m[k] + skin_m_;
                near_wall_[k] = near;
                if (!near)
                    for (int w = 0; w < kWallCount; ++w) (*wall_es_N)[w][k] = 0.0;
            }
            bool near_any = near_wall_[k] != 0;
            const double reach_m = d.r_m[k] + margin_m;
            for (std::size_t t = 0; t < tool_count; ++t) {
                const Tool& tool = tools[t];
                bool near = wholes_[t].near(c, reach_m);
                std::uint64_t pieces = ~std::uint64_t{0};  // without the pieces' boxes, every piece
                if (near && tool.piece_boxes_m.size() == tool.settings.pieces.size())
                    pieces = boxes_[t].near(c - tool.offset_m, reach_m, near);
                tool_slot_[t][k] = near ? 0 : -1;
                near_pieces_[t][k] = pieces;
                if (!near) tool_es_N[t][k] = 0.0;
                mine[t] += near;
                near_any = near_any || near;
            }
            mine[tool_count] += near_any;
        }
#pragma omp barrier
#pragma omp single
        {
            // Row th + 1 holds thread th's counts; row th becomes where they start, the last row the totals.
            for (std::size_t c = 0; c < counted; ++c) {
                std::size_t running = 0;
                for (std::size_t th = 0; th < threads; ++th) {
                    const std::size_t count = counts_[(th + 1) * stride + c];
                    counts_[th * stride + c] = running;
                    running += count;
                }
                counts_[threads * stride + c] = running;
            }
            const std::size_t* total = counts_.data() + threads * stride;
            for (std::size_t t = 0; t < tool_count; ++t) {
                tool_discs_[t].resize(total[t]);
                tool_pieces_[t].resize(total[t]);
            }
            near_any_.resize(total[tool_count]);
        }
        std::size_t* at = counts_.data() + thread * stride;
        for (std::size_t k = first; k < end; ++k) {
            bool near_any = near_wall_[k] != 0;
            for (std::size_t t = 0; t < tool_count; ++t) {
                if (tool_slot_[t][k] < 0) continue;
                const std::size_t slot = at[t]++;
                tool_slot_[t][k] = static_cast<std::int32_t>(slot);
                tool_discs_[t][slot] = static_cast<std::int32_t>(k);
                tool_pieces_[t][slot] = near_pieces_[t][k];
                near_any = true;
            }
            if (near_any) near_any_[at[tool_count]++] = static_cast<std::int32_t>(k);
        }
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
