#pragma once
// The metrics on which two runs of one scenario are held to agree, each with
// both values, the difference, the tolerance and a verdict.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "simulation/run_simulation.hpp"

namespace soilbin {

struct Metric {
    std::string name;
    std::string unit;
    double reference = 0.0;
    double box2d = 0.0;
    double difference = 0.0;  // what the tolerance applies to (see `rule`)
    double tolerance = 0.0;
    std::string rule;  // how difference and tolerance are meant, in words
    bool pass = false;
};

std::vector<Metric> compare_runs(const Scenario& scenario, const EngineRun& reference, const EngineRun& box2d,
                                 const Discs& initial);

// Weighted overlap sum(min) / sum(max) of two maps of the fraction of bonds
// broken per grid cell (1: the same map; 0: disjoint). Bonds are placed at
// their midpoint at bonding time.
double broken_map_overlap(const Discs& initial, const bonds::BondTable& a, const bonds::BondTable& b, double cell_m);

// RMS(other - ref) / RMS(ref) over the common length of two histories.
double rms_relative_difference(const std::vector<double>& ref, const std::vector<double>& other);
// RMS over discs of the distance between their places in a and in b.
double rms_distance_m(const Discs& a, const Discs& b);

nlohmann::json metric_json(const Metric& m);

}  // namespace soilbin
