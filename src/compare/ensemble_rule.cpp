#include "compare/ensemble_rule.hpp"

#include <cmath>

namespace soilbin {

Spread spread_of(const std::vector<double>& values) {
    Spread s;
    s.n = values.size();
    if (s.n == 0) return s;
    for (const double v : values) s.mean += v;
    s.mean /= static_cast<double>(s.n);
    if (s.n < 2) return s;
    double sum_sq = 0.0;
    for (const double v : values) sum_sq += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(sum_sq / static_cast<double>(s.n - 1));
    return s;
}

EnsembleVerdict judge(const EnsembleStatistic& s) {
    EnsembleVerdict v;
    v.reference = spread_of(s.reference);
    v.box2d = spread_of(s.box2d);
    v.difference = v.box2d.mean - v.reference.mean;
    if (v.reference.n == 0 || v.box2d.n == 0) return v;  // nothing to judge: fails
    const double scale = std::sqrt(1.0 / static_cast<double>(v.reference.n) + 1.0 / static_cast<double>(v.box2d.n));
    v.tolerance = kSpreads * v.reference.sd * scale + s.floor.absolute + s.floor.relative * std::fabs(v.reference.mean);
    switch (s.sided) {
        case Sided::both: v.pass = std::fabs(v.difference) <= v.tolerance; break;
        case Sided::higher_is_better: v.pass = v.difference >= -v.tolerance; break;
        case Sided::lower_is_better: v.pass = v.difference <= v.tolerance; break;
    }
    return v;
}

}  // namespace soilbin
