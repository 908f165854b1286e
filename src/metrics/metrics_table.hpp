#pragma once
// The failure metrics as a short table for the terminal, one row per tool, SI
// units in the column heads; "-" where a metric is null.
#include <string>

#include <nlohmann/json.hpp>

namespace soilbin::metrics {

std::string metrics_table(const nlohmann::json& metrics);

}  // namespace soilbin::metrics
