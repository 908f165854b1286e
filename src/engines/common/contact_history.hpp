#pragma once
// What an engine's contacts remember from step to step beyond the World: the
// tangential spring e_s (eq. 4) of each disc pair, and of each disc against
// each wall and each tool. A checkpoint holds it, so that a resumed run steps
// on with the springs the interrupted one had.
#include <stdexcept>
#include <vector>

#include "engines/common/close_pairs.hpp"

namespace soilbin {

struct ContactHistory {
    std::vector<PairSpring> pairs;             // sorted by (i, j); a pair absent holds none (+0)
    std::vector<std::vector<double>> walls_N;  // [wall][disc]
    std::vector<std::vector<double>> tools_N;  // [tool][disc]
};

// Throws std::invalid_argument where `history` is not of this many walls, tools and discs.
inline void check_contact_history(const ContactHistory& history, std::size_t walls, std::size_t tools,
                                  std::size_t discs) {
    if (history.walls_N.size() != walls || history.tools_N.size() != tools)
        throw std::invalid_argument("a contact history of other walls or tools");
    for (const auto* surfaces : {&history.walls_N, &history.tools_N})
        for (const std::vector<double>& springs : *surfaces)
            if (springs.size() != discs) throw std::invalid_argument("a contact history of other discs");
}

}  // namespace soilbin
