#pragma once
// The numbers of a run's summary.json as named columns, and the statistics
// of a column over the seeds of one grid point.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace soilbin::sweep {

// Every number (and boolean, as 0 or 1) of a summary, in its order, named by
// its path: "bonds_broken.tensile", and for a list of objects named by a
// "tool" or "name" member, "metrics.failure_zones.left-shank.area_m2". Lists
// of anything else (profiles, outlines) are not scalars and are left out, as
// are strings.
std::vector<std::pair<std::string, double>> summary_scalars(const nlohmann::json& summary);

struct ColumnStats {
    std::size_t n = 0;
    double mean = 0.0, sd = 0.0, min = 0.0, max = 0.0;
    // The 95% interval of the mean, mean -+ t(0.975, n - 1) sd / sqrt(n)
    // (Student's t); sd and the interval are NaN for a single value.
    double ci95_low = 0.0, ci95_high = 0.0;
};

// The sample statistics (sd with n - 1); n = 0 gives NaNs.
ColumnStats column_stats(const std::vector<double>& values);

// Student's t quantile at 0.975 for `dof` degrees of freedom (>= 1).
double student_t_975(std::size_t dof);

}  // namespace soilbin::sweep
