#include "metrics/fabric.hpp"

#include <cmath>
#include <complex>

namespace soilbin::metrics {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;

// Folded to [0, pi): the same for either order of the ends, and a horizontal
// bond gets sin = 0 exactly, not sin(pi) ~ 1e-16, which would turn a principal
// direction of 0 into 179.99999...
double direction_rad(Vec2 from, Vec2 to) {
    const Vec2 d = to - from;
    double theta = std::atan2(d.y, d.x);  // (-pi, pi]
    if (theta < 0.0) theta += kPi;
    if (theta >= kPi) theta -= kPi;
    return theta;
}
}  // namespace

double bond_direction_deg(Vec2 from, Vec2 to) { return direction_rad(from, to) * kDegPerRad; }

bool near_lattice_direction(double direction_deg) {
    // 0, 60, 120 mod 180 are the multiples of 60 (180 is 0 again).
    const double within = std::fmod(std::fmod(direction_deg, 60.0) + 60.0, 60.0);
    return within <= kLatticeToleranceDeg || within >= 60.0 - kLatticeToleranceDeg;
}

std::vector<std::size_t> bonds_per_disc(std::size_t discs, const std::vector<BondEnds>& bonds) {
    std::vector<std::size_t> z(discs, 0);
    for (const BondEnds& b : bonds) ++z[b.i], ++z[b.j];
    return z;
}

Fabric fabric(const std::vector<Vec2>& centre_m, const std::vector<BondEnds>& bonds) {
    Fabric f;
    f.discs = centre_m.size();
    f.bonds = bonds.size();
    if (f.discs > 0) f.coordination_number = 2.0 * static_cast<double>(f.bonds) / static_cast<double>(f.discs);

    // exp(6 i theta) is the same seen from either end (6 * 180 degrees is a
    // whole number of turns), so each bond adds one term to both its discs.
    std::vector<std::complex<double>> psi6_sum(f.discs, 0.0);
    const std::vector<std::size_t> z = bonds_per_disc(f.discs, bonds);
    double xx = 0.0, xy = 0.0, yy = 0.0;
    std::size_t near = 0;
    for (const BondEnds& b : bonds) {
        const double theta = direction_rad(centre_m[b.i], centre_m[b.j]);
        const std::complex<double> term = std::polar(1.0, 6.0 * theta);
        psi6_sum[b.i] += term;
        psi6_sum[b.j] += term;
        const double c = std::cos(theta), s = std::sin(theta);
        xx += c * c, xy += c * s, yy += s * s;
        if (near_lattice_direction(theta * kDegPerRad)) ++near;
    }

    double psi6_total = 0.0;
    for (std::size_t k = 0; k < f.discs; ++k) {
        // One bond makes |psi6| = 1 whatever its direction: it says nothing of order.
        if (z[k] < 2) continue;
        psi6_total += std::abs(psi6_sum[k]) / static_cast<double>(z[k]);
        ++f.psi6_discs;
    }
    if (f.psi6_discs > 0) f.mean_abs_psi6 = psi6_total / static_cast<double>(f.psi6_discs);

    if (f.bonds == 0) return f;
    const double n = static_cast<double>(f.bonds);
    f.fxx = xx / n, f.fxy = xy / n, f.fyy = yy / n;
    // The eigenvalues of [[a, b], [b, c]] are (a + c)/2 +/- sqrt(((a - c)/2)^2 + b^2).
    const double a = *f.fxx, b = *f.fxy, c = *f.fyy;
    const double spread = std::sqrt((a - c) * (a - c) + 4.0 * b * b);  // l1 - l2
    f.anisotropy = 2.0 * spread / (a + c);
    f.fraction_near_lattice = static_cast<double>(near) / n;
    if (*f.anisotropy >= kIsotropicAnisotropy) {
        double deg = 0.5 * std::atan2(2.0 * b, a - c) * kDegPerRad;  // (-90, 90]
        if (deg < 0.0) deg += 180.0;
        if (deg >= 180.0) deg -= 180.0;
        f.principal_direction_deg = deg;
    }
    return f;
}

}  // namespace soilbin::metrics
