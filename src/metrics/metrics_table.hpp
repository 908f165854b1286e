#pragma once
// The failure metrics as a short table for the terminal, one row per tool, SI
// units in the column heads; "-" where a metric is null.
#include <string>

#include <nlohmann/json.hpp>

namespace soilbin::metrics {

std::string metrics_table(const nlohmann::json& metrics);

// summary.json's `fabric` object: one row each for `initial` and `final`.
std::string fabric_table(const nlohmann::json& fabric);

}  // namespace soilbin::metrics
