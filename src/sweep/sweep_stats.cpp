#include "sweep/sweep_stats.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace soilbin::sweep {

namespace {

// A list of objects that each name themselves ("tool", "name"): its members
// are known by that name, not by their place.
const nlohmann::json* member_name(const nlohmann::json& element) {
    if (!element.is_object()) return nullptr;
    for (const char* key : {"tool", "name"})
        if (auto it = element.find(key); it != element.end() && it->is_string()) return &*it;
    return nullptr;
}

void collect(const nlohmann::json& node, const std::string& path, std::vector<std::pair<std::string, double>>& out) {
    const auto child = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
    if (node.is_object()) {
        for (auto it = node.begin(); it != node.end(); ++it) collect(it.value(), child(it.key()), out);
    } else if (node.is_array()) {
        for (const nlohmann::json& element : node)
            if (const nlohmann::json* name = member_name(element))
                collect(element, child(name->get<std::string>()), out);
    } else if (node.is_boolean()) {
        out.emplace_back(path, node.get<bool>() ? 1.0 : 0.0);
    } else if (node.is_number()) {
        out.emplace_back(path, node.get<double>());
    }
}

}  // namespace

std::vector<std::pair<std::string, double>> summary_scalars(const nlohmann::json& summary) {
    std::vector<std::pair<std::string, double>> out;
    collect(summary, "", out);
    return out;
}

double student_t_975(std::size_t dof) {
    // Two-sided 95% quantiles of Student's t, dof 1..30, then 40, 60, 120 and the normal.
    static constexpr std::array<double, 30> kSmall = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060,
                                                      2.2622,  2.2281, 2.2010, 2.1788, 2.1604, 2.1448, 2.1314, 2.1199,
                                                      2.1098,  2.1009, 2.0930, 2.0860, 2.0796, 2.0739, 2.0687, 2.0639,
                                                      2.0595,  2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
    if (dof == 0) return NAN;
    if (dof <= kSmall.size()) return kSmall[dof - 1];
    // Beyond 30, linear in 1/dof between the tabulated points (exact to 1e-3).
    static constexpr std::array<std::pair<double, double>, 4> kLarge = {
        {{30, 2.0423}, {40, 2.0211}, {60, 2.0003}, {120, 1.9799}}};
    const double inv = 1.0 / static_cast<double>(dof);
    for (std::size_t k = 0; k + 1 < kLarge.size(); ++k) {
        const auto [d0, t0] = kLarge[k];
        const auto [d1, t1] = kLarge[k + 1];
        if (static_cast<double>(dof) <= d1) return t0 + (t1 - t0) * (inv - 1.0 / d0) / (1.0 / d1 - 1.0 / d0);
    }
    return 1.95996 + (1.9799 - 1.95996) * inv * 120.0;
}

ColumnStats column_stats(const std::vector<double>& values) {
    ColumnStats s;
    s.n = values.size();
    if (values.empty()) {
        s.mean = s.sd = s.min = s.max = s.ci95_low = s.ci95_high = NAN;
        return s;
    }
    const double n = static_cast<double>(s.n);
    s.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
    s.min = *std::min_element(values.begin(), values.end());
    s.max = *std::max_element(values.begin(), values.end());
    if (s.n < 2) {
        s.sd = s.ci95_low = s.ci95_high = NAN;
        return s;
    }
    double squares = 0.0;
    for (const double v : values) squares += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(squares / (n - 1.0));
    const double half = student_t_975(s.n - 1) * s.sd / std::sqrt(n);
    s.ci95_low = s.mean - half;
    s.ci95_high = s.mean + half;
    return s;
}

}  // namespace soilbin::sweep
