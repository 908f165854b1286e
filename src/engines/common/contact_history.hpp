#pragma once
// What an engine's contacts remember from step to step beyond the World: the
// tangential spring e_s (eq. 4) of each disc pair, and of each disc against
// each wall and each tool. A checkpoint holds it, so that a resumed run steps
// on with the springs the interrupted one had.
#include <vector>

#include "engines/common/close_pairs.hpp"

namespace soilbin {

struct ContactHistory {
    std::vector<PairSpring> pairs;             // sorted by (i, j); a pair absent holds none (+0)
    std::vector<std::vector<double>> walls_N;  // [wall][disc]
    std::vector<std::vector<double>> tools_N;  // [tool][disc]
};

}  // namespace soilbin
