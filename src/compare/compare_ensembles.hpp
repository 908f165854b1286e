#pragma once
// `soilbin compare --seeds N`: the verdict on the hybrid from the reference
// kernel's own spread. One bed is prepared; the reference kernel runs it from
// N perturbed starts (each disc moved by up to the float spacing 0.8 m from
// Box2D's origin, the size of what the hybrid's float positions do to it),
// the hybrid from the bed itself (or from M perturbed starts of its own), and
// each statistic of the runs is judged by ensemble_rule.hpp. Trajectories
// (final positions, the kinetic energy's history) are judged only while the
// reference members have not parted yet: past that horizon they are
// information (docs/box2d-engine.md).
#include "compare/compare_engines.hpp"

namespace soilbin {

struct EnsembleOptions {
    int reference_members = 4;  // N >= 2
    int box2d_members = 1;      // M >= 1; 1: the bed as it is
};

// Writes DIR/reference-1..N/, DIR/box2d/ (or box2d-1..M/), compare.json and compare.md.
CompareResult compare_ensembles(const Scenario& reference_scenario, const Scenario& box2d_scenario,
                                const CompareOptions& options, const EnsembleOptions& ensemble,
                                const EngineFactory& box2d_factory = {});

// The bed with each disc moved in x and y by up to `amplitude_m`, member's own draw (a fixed sequence per member).
World perturbed_start(const World& bed, std::uint64_t member, double amplitude_m);

// The float spacing 0.8 m from the origin: the perturbation of a start.
constexpr double kStartPerturbation_m = 6.0e-8;

// The first frame time at which two runs' discs (frames of each folder) lie
// farther apart than `threshold_m` (RMS over discs), averaged over all pairs
// of folders; negative if they never do.
double parting_time_s(const std::vector<std::filesystem::path>& runs, double threshold_m);

}  // namespace soilbin
