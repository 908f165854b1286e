#include "metrics/metrics_table.hpp"

#include <cstdio>

namespace soilbin::metrics {

namespace {
// A value of a per-tool list, by the tool's row and key; "-" for null or absent.
std::string cell(const nlohmann::json& metrics, const char* list, std::size_t row, const char* key,
                 const char* format) {
    if (!metrics.contains(list) || row >= metrics[list].size()) return "-";
    const nlohmann::json& entry = metrics[list][row];
    if (!entry.contains(key) || !entry[key].is_number()) return "-";
    char text[48];
    std::snprintf(text, sizeof text, format, entry[key].get<double>());
    return text;
}
}  // namespace

std::string metrics_table(const nlohmann::json& m) {
    std::string out;
    char line[512];
    std::snprintf(line, sizeof line, "%-16s %12s %15s %12s %13s %16s %15s %10s %14s\n", "tool", "zone_area_m2",
                  "enclosing_deg", "heave_max_m", "heave_mean_m", "porosity_before", "porosity_after", "work_J",
                  "mean_power_W");
    out += line;
    const std::size_t tools = m.contains("failure_zones") ? m["failure_zones"].size() : 0;
    for (std::size_t t = 0; t < tools; ++t) {
        const std::string name = m["failure_zones"][t].value("tool", "?");
        std::snprintf(line, sizeof line, "%-16s %12s %15s %12s %13s %16s %15s %10s %14s\n", name.c_str(),
                      cell(m, "failure_zones", t, "area_m2", "%.4g").c_str(),
                      cell(m, "failure_plane_angle_deg", t, "enclosing_deg", "%.1f").c_str(),
                      cell(m, "surface_heave_m", t, "max_m", "%.3g").c_str(),
                      cell(m, "surface_heave_m", t, "mean_m", "%.3g").c_str(),
                      cell(m, "loosening", t, "porosity_initial", "%.3f").c_str(),
                      cell(m, "loosening", t, "porosity_final", "%.3f").c_str(),
                      cell(m, "tools", t, "work_J", "%.4g").c_str(),
                      cell(m, "tools", t, "mean_power_W", "%.4g").c_str());
        out += line;
    }
    const nlohmann::json fraction = m.value("undisturbed_broken_fraction", nlohmann::json(nullptr));
    if (fraction.is_number())
        std::snprintf(line, sizeof line, "undisturbed broken fraction %.4f (of %lld bonds outside every zone)\n",
                      fraction.get<double>(), m.value("undisturbed_bonds", 0LL));
    else
        std::snprintf(line, sizeof line, "undisturbed broken fraction - (no bonds outside the zones)\n");
    out += line;
    return out;
}

std::string fabric_table(const nlohmann::json& f) {
    auto number = [](const nlohmann::json& entry, const char* key, const char* format) -> std::string {
        if (!entry.contains(key) || !entry[key].is_number()) return "-";
        char text[48];
        std::snprintf(text, sizeof text, format, entry[key].get<double>());
        return text;
    };
    std::string out;
    char line[512];
    std::snprintf(line, sizeof line, "%-16s %8s %20s %14s %11s %14s %22s\n", "fabric", "bonds", "coordination_number",
                  "mean_abs_psi6", "anisotropy", "direction_deg", "fraction_near_lattice");
    out += line;
    for (const char* when : {"initial", "final"}) {
        if (!f.contains(when)) continue;
        const nlohmann::json& e = f[when];
        std::snprintf(line, sizeof line, "%-16s %8s %20s %14s %11s %14s %22s\n", when,
                      number(e, "bonds", "%.0f").c_str(), number(e, "coordination_number", "%.3f").c_str(),
                      number(e, "mean_abs_psi6", "%.3f").c_str(), number(e, "anisotropy", "%.3f").c_str(),
                      number(e, "principal_direction_deg", "%.1f").c_str(),
                      number(e, "fraction_near_lattice", "%.3f").c_str());
        out += line;
    }
    return out;
}

}  // namespace soilbin::metrics
