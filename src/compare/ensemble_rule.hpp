#pragma once
// The verdict of `soilbin compare --seeds N` on one statistic: the reference
// kernel's ensemble (N perturbed starts of one bed) gives its mean and sd,
// and the hybrid (one run, or the mean of M) passes when it lies within the
// spread that N and M draws of one distribution would show
// (docs/box2d-engine.md):
//
//   |mean_box2d - mean_reference| <= k sd_reference sqrt(1/N + 1/M) + floor
//
// with k from Student's t on N - 1 degrees of freedom (spread_multiplier):
// the sd comes from N draws and is itself uncertain, so that a faithful
// engine fails any of the judged statistics in at most 5 % of comparisons
// (Bonferroni over them), were they normal. The floor is for statistics the chaos leaves alone (sd
// ~0: the first failure, the first stroke's peak force), where only float
// rounding separates the engines. A one-sided statistic (a map overlap, where
// higher is better; a distance between runs, where lower is) fails only on
// the wrong side.
#include <string>
#include <vector>

namespace soilbin {

// The chance that a faithful engine fails a comparison anywhere.
constexpr double kFalseFailRate = 0.05;

// How many of the reference's sd (scaled to N and M) a statistic may lie
// off, with N reference members and `judged` statistics judged: the two-sided
// t quantile at 1 - kFalseFailRate / (2 judged), N - 1 degrees of freedom
// (9.5 for 4 members and 20 statistics, 4.6 for 8). members >= 2.
double spread_multiplier(std::size_t members, std::size_t judged);

struct Spread {
    double mean = 0.0;
    double sd = 0.0;  // sample sd (n - 1); 0 for a single value
    std::size_t n = 0;
};
Spread spread_of(const std::vector<double>& values);

struct Floor {
    double absolute = 0.0;  // in the statistic's unit
    double relative = 0.0;  // of |reference mean|
};

enum class Sided { both, higher_is_better, lower_is_better };

struct EnsembleStatistic {
    std::string name, unit;
    std::vector<double> reference, box2d;  // one value per member
    Floor floor;
    Sided sided = Sided::both;
    bool verdict = true;  // false: information only (a trajectory past the horizon)
};

struct EnsembleVerdict {
    Spread reference, box2d;
    double difference = 0.0;  // box2d mean - reference mean
    double tolerance = 0.0;
    bool pass = false;
};
// k: spread_multiplier.
EnsembleVerdict judge(const EnsembleStatistic& s, double k);

}  // namespace soilbin
