#include "metrics/bed_fabric.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace soilbin::metrics {

namespace {
nlohmann::json or_null(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
}  // namespace

Fabric intact_bond_fabric(const World& world) {
    std::vector<Vec2> centres;
    centres.reserve(world.discs.size());
    for (std::size_t k = 0; k < world.discs.size(); ++k) centres.push_back(world.discs.position(k));
    std::vector<BondEnds> bonds;
    for (std::size_t b = 0; b < world.bonds.size(); ++b) {
        const auto k = static_cast<std::int32_t>(b);
        if (world.bonds.intact(k))
            bonds.push_back(
                {static_cast<std::size_t>(world.bonds.first(k)), static_cast<std::size_t>(world.bonds.second(k))});
    }
    return fabric(centres, bonds);
}

Fabric saved_bond_fabric(const pictures::DiscPositions& discs, const std::vector<pictures::SavedBond>& saved,
                         bool intact_only) {
    std::vector<BondEnds> bonds;
    for (const pictures::SavedBond& b : saved)
        if (!intact_only || b.mode == bonds::FailureMode::none) bonds.push_back({b.i, b.j});
    return fabric(discs.centre_m, bonds);
}

nlohmann::json fabric_json(const Fabric& f) {
    return {{"discs", f.discs},
            {"bonds", f.bonds},
            {"coordination_number", or_null(f.coordination_number)},
            {"mean_abs_psi6", or_null(f.mean_abs_psi6)},
            {"psi6_discs", f.psi6_discs},
            {"fabric_tensor", {{"xx", or_null(f.fxx)}, {"xy", or_null(f.fxy)}, {"yy", or_null(f.fyy)}}},
            {"anisotropy", or_null(f.anisotropy)},
            {"principal_direction_deg", or_null(f.principal_direction_deg)},
            {"fraction_near_lattice", or_null(f.fraction_near_lattice)}};
}

nlohmann::json fabric_summary(const Fabric& initial, const Fabric& final) {
    return {{"lattice_tolerance_deg", kLatticeToleranceDeg},
            {"initial", fabric_json(initial)},
            {"final", fabric_json(final)}};
}

nlohmann::json fabric_summary(const std::filesystem::path& dir) {
    const pictures::DiscPositions initial = pictures::read_particles(dir / "particles_initial.csv");
    const pictures::DiscPositions final = pictures::read_particles(dir / "particles_final.csv");
    const std::vector<pictures::SavedBond> bonds = pictures::read_bonds(dir / "bonds_final.csv");
    for (const pictures::SavedBond& b : bonds)
        if (b.i >= initial.size() || b.j >= initial.size() || b.i >= final.size() || b.j >= final.size())
            throw std::runtime_error((dir / "bonds_final.csv").string() + ": a bond names disc " +
                                     std::to_string(std::max(b.i, b.j)) + ", past the particle files");
    return fabric_summary(saved_bond_fabric(initial, bonds, false), saved_bond_fabric(final, bonds, true));
}

}  // namespace soilbin::metrics
