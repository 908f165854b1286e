#pragma once
// Runs a lab test in this process from scenario text, as `soilbin run` would,
// into /tmp/soilbin-lab-<tag>, and returns summary.json's "lab".
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/load_scenario.hpp"
#include "simulation/run_simulation.hpp"

namespace soilbin::testing {

inline nlohmann::json run_lab_test(const std::string& toml, const std::string& tag,
                                   const std::vector<std::string>& overrides = {}) {
    const Scenario s =
        load_scenario_from_string(toml, std::string(SOILBIN_SOURCE_DIR) + "/tests/lab/" + tag + ".toml", overrides);
    RunOptions options;
    options.out_dir = "/tmp/soilbin-lab-" + tag;
    options.show_progress = false;
    return run_simulation(s, options)["lab"];
}

// Table 2's springs, friction, cohesion and d_c.
inline const char* const kTable2Contact = R"(
[contact]
kn_N_per_m = 9.0e5
kt_N_per_m = 6.75e5
ks_N_per_m = 9.0e4
friction_deg = 50.9
cohesion_N = 65.9
dc = 0.005
)";

}  // namespace soilbin::testing
