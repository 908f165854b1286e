#pragma once
// --set KEY=VALUE overrides: change keys of a parsed scenario table before it
// is read, so that a run can vary one parameter without editing the file.
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace soilbin {

// "run.duration_s=0.1" sets the key (array indices allowed, as in
// "tools[0].motion.amplitude_m=0.004") to the TOML value on the right of the
// first '=', creating intermediate tables as needed; an index equal to an
// array's length appends to it. A right-hand side that is not a TOML value
// (e.g. explicit) is taken as a plain string. Returns the canonical path it
// set, for TomlReader's "(from --set)" messages. Throws ScenarioError (see
// scenario/load_scenario.hpp) on bad syntax or a path through a non-table.
std::string apply_override(toml::table& root, std::string_view key_equals_value);

// Applies each override in order; returns the set of paths they set. Throws
// one ScenarioError naming every override that failed.
std::set<std::string> apply_overrides(toml::table& root, const std::vector<std::string>& overrides);

}  // namespace soilbin
