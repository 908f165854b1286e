// The table `soilbin metrics` prints: one row per tool, SI units in the
// heads, "-" for a metric the JSON leaves null.
#include <catch2/catch.hpp>

#include <algorithm>

#include "metrics/metrics_table.hpp"

TEST_CASE("the metrics table has a row per tool and a dash for a null metric", "[metrics][table]") {
    const nlohmann::json m = nlohmann::json::parse(R"({
        "failure_zones": [{"tool": "left-shank", "area_m2": 0.0454}, {"tool": "fixed", "area_m2": 0.0}],
        "failure_plane_angle_deg": [{"angle_deg": 48.0, "enclosing_deg": 55.0}, {"enclosing_deg": null}],
        "surface_heave_m": [{"max_m": 0.037, "mean_m": 0.023}, {"max_m": 0.0, "mean_m": 0.0}],
        "loosening": [{"porosity_initial": 0.136, "porosity_final": 0.198}, {"porosity_initial": 0.1, "porosity_final": 0.1}],
        "tools": [{"work_J": 129.5, "mean_power_W": 129.5}, {"work_J": 0.0, "mean_power_W": null}],
        "undisturbed_bonds": 21252, "undisturbed_broken_fraction": 0.077})");
    const std::string table = soilbin::metrics::metrics_table(m);
    CHECK_THAT(table, Catch::Contains("zone_area_m2"));
    CHECK_THAT(table, Catch::Contains("mean_power_W"));
    CHECK_THAT(table, Catch::Contains("left-shank"));
    CHECK_THAT(table, Catch::Contains("0.0454"));
    CHECK_THAT(table, Catch::Contains("55.0"));  // the enclosing plane, not the edge fit
    CHECK_THAT(table, !Catch::Contains("48.0"));
    CHECK_THAT(table, Catch::Contains("0.198"));
    CHECK_THAT(table, Catch::Contains("129.5"));
    CHECK_THAT(table, Catch::Contains("0.0770 (of 21252 bonds"));
    const std::string fixed_row = table.substr(table.find("fixed"));
    CHECK(std::count(fixed_row.begin(), fixed_row.begin() + static_cast<long>(fixed_row.find('\n')), '-') == 2);
}
