#pragma once
// Loading a scenario: parse the TOML file, apply --set overrides, read every
// key into a Scenario, validate it and report unknown keys. Every problem
// found is collected and thrown together in one ScenarioError, so that a user
// fixes a file in one go. Nothing here writes files.
// docs/scenario-format.md lists every key, its unit, default and rule.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "scenario/scenario.hpp"

namespace soilbin {

struct ScenarioError : std::runtime_error {
    // Each message names the file, the line where one applies (or
    // "(from --set)"), the key and what was wrong. what() joins them with newlines.
    explicit ScenarioError(std::vector<std::string> messages);
    std::vector<std::string> messages;
};

Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// A scenario file's text, for loading it many times (a sweep's points);
// throws ScenarioError where it is missing or cannot be read.
std::string read_scenario_text(const std::filesystem::path& file);

// As load_scenario, for TOML text in memory; `pretend_path` is the name used
// in messages and the folder that a relative packing.file is relative to.
Scenario load_scenario_from_string(std::string_view toml_text, const std::filesystem::path& pretend_path,
                                   const std::vector<std::string>& overrides = {});

// The scenario's table after overrides, with a relative packing.file made
// absolute, for a run to save as its results' scenario.toml (which then loads
// from anywhere). Parses and applies overrides only: it does not validate
// (call load_scenario for that). Throws ScenarioError on a parse error or a
// bad override.
toml::table resolved_scenario_table(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
// The text of a run's scenario.toml: a comment naming the file and the
// overrides as given, then resolved_scenario_table.
std::string resolved_scenario_text(const std::string& file_as_given, const std::vector<std::string>& overrides);
toml::table resolved_scenario_table_from_string(std::string_view toml_text, const std::filesystem::path& pretend_path,
                                                const std::vector<std::string>& overrides = {});

}  // namespace soilbin
