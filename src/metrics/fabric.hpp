#pragma once
// The fabric of a set of bonds (docs/metrics.md): how many bonds a disc has,
// how hexagonal its bonds' directions are, and which way they lean. Tells a
// disordered soil from a crystal: a triangular lattice gives mean |psi6| = 1
// and every bond near 0, 60 or 120 degrees, a disordered bed |psi6| ~ 0.3-0.5
// and a quarter of its bonds there.
#include <cstddef>
#include <optional>
#include <vector>

#include "geometry/vec2.hpp"

namespace soilbin::metrics {

struct BondEnds {
    std::size_t i = 0, j = 0;  // index the positions
};

struct Fabric {
    std::size_t discs = 0, bonds = 0;
    // 2 bonds / discs over all the discs, those with no bond included; null without discs.
    std::optional<double> coordination_number;
    // The mean over the discs with at least 2 bonds of |(1/z) sum exp(6 i theta)|;
    // null when there are none. psi6_discs: how many that mean is over.
    std::optional<double> mean_abs_psi6;
    std::size_t psi6_discs = 0;
    // F = (1/N_b) sum n n^T; the rest below are null without bonds.
    std::optional<double> fxx, fxy, fyy;
    std::optional<double> anisotropy;  // 2 (l1 - l2) / (l1 + l2), in [0, 2]
    // The angle of l1's eigenvector from +x counter-clockwise, in [0, 180);
    // null too where F is isotropic (anisotropy below kIsotropicAnisotropy).
    std::optional<double> principal_direction_deg;
    // The share of bonds whose direction mod 180 degrees lies within
    // kLatticeToleranceDeg of 0, 60 or 120 degrees.
    std::optional<double> fraction_near_lattice;
};

inline constexpr double kLatticeToleranceDeg = 7.5;
// Below this F has no direction worth naming: rounding alone gives a perfect
// triangular lattice about 1e-16.
inline constexpr double kIsotropicAnisotropy = 1e-9;

// A bond's direction angle from disc i to disc j, in [0, 180) degrees: a bond
// has no sense, so theta and theta + 180 are one direction.
double bond_direction_deg(Vec2 from, Vec2 to);

// Whether a direction (degrees, any range) lies within kLatticeToleranceDeg of 0, 60 or 120 mod 180.
bool near_lattice_direction(double direction_deg);

// Each disc's bond count; bonds naming a disc past the end are an error of the caller.
std::vector<std::size_t> bonds_per_disc(std::size_t discs, const std::vector<BondEnds>& bonds);

Fabric fabric(const std::vector<Vec2>& centre_m, const std::vector<BondEnds>& bonds);

}  // namespace soilbin::metrics
