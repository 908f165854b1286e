#pragma once
// The joints in the normal direction (Fig. 5 of the paper): whether each
// spring-dashpot may act only one way, or both.

namespace soilbin::bonds {

enum class NormalJoints {
    // Fig. 5: the compression spring-dashpot (eq. 2) sits behind a no-tension
    // joint, so it never pulls; the tension one (eq. 3) behind a
    // no-compression joint, so it never pushes. An unbonded contact, a wall
    // and a tool have the compression branch only.
    fig5,
    // Eqs. 2 and 3 as written, with nothing between: a dashpot may pull a
    // separating contact or push a closing bond in tension.
    linear,
};

}  // namespace soilbin::bonds
