#include "compare/ensemble_rule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "compare/student_t.hpp"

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

double spread_multiplier(std::size_t members, std::size_t judged) {
    if (members < 2) throw std::invalid_argument("an ensemble's sd needs at least two members");
    const double tail = kFalseFailRate / (2.0 * static_cast<double>(std::max<std::size_t>(judged, 1)));
    return student_t_quantile(1.0 - tail, static_cast<double>(members - 1));
}

EnsembleVerdict judge(const EnsembleStatistic& s, double k) {
    EnsembleVerdict v;
    v.reference = spread_of(s.reference);
    v.box2d = spread_of(s.box2d);
    v.difference = v.box2d.mean - v.reference.mean;
    if (v.reference.n == 0 || v.box2d.n == 0) return v;  // nothing to judge: fails
    const double scale = std::sqrt(1.0 / static_cast<double>(v.reference.n) + 1.0 / static_cast<double>(v.box2d.n));
    v.tolerance = k * v.reference.sd * scale + s.floor.absolute + s.floor.relative * std::fabs(v.reference.mean);
    switch (s.sided) {
        case Sided::both: v.pass = std::fabs(v.difference) <= v.tolerance; break;
        case Sided::higher_is_better: v.pass = v.difference >= -v.tolerance; break;
        case Sided::lower_is_better: v.pass = v.difference <= v.tolerance; break;
    }
    return v;
}

}  // namespace soilbin
