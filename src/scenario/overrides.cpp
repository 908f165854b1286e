#include "scenario/overrides.hpp"

#include <stdexcept>

#include "scenario/load_scenario.hpp"
#include "scenario/toml_reader.hpp"

namespace soilbin {

namespace {

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t\r\n");
    return s.substr(first, last - first + 1);
}

[[noreturn]] void fail(std::string_view override_text, const std::string& why) {
    throw ScenarioError({"--set '" + std::string(override_text) + "': " + why});
}

// The right-hand side as a TOML value, or as a plain string when it is not
// one (so that --set contact.damping=explicit needs no quotes).
toml::table parse_value(std::string_view rhs) {
    try {
        toml::table parsed = toml::parse("v = " + std::string(rhs), kOverrideSourceName);
        if (parsed.contains("v")) return parsed;
    } catch (const toml::parse_error&) {
        // not a TOML value: fall through to a plain string
    }
    toml::table as_string;
    as_string.insert_or_assign("v", std::string(rhs));
    return as_string;
}

// A new empty container of the kind the next step needs.
void insert_container(toml::table& table, const std::string& key, bool want_array) {
    if (want_array)
        table.insert_or_assign(key, toml::array{});
    else
        table.insert_or_assign(key, toml::table{});
}

void push_container(toml::array& array, bool want_array) {
    if (want_array)
        array.push_back(toml::array{});
    else
        array.push_back(toml::table{});
}

// Moves `value` (any node type) into `table[key]` or `array[index]`.
void store(toml::table& table, const std::string& key, toml::node& value) {
    value.visit([&](auto& v) { table.insert_or_assign(key, std::move(v)); });
}

void store(toml::array& array, std::size_t index, toml::node& value) {
    value.visit([&](auto& v) {
        if (index < array.size())
            array.replace(array.cbegin() + static_cast<std::ptrdiff_t>(index), std::move(v));
        else
            array.push_back(std::move(v));
    });
}

}  // namespace

std::string apply_override(toml::table& root, std::string_view key_equals_value) {
    const auto equals = key_equals_value.find('=');
    if (equals == std::string_view::npos) fail(key_equals_value, "expected KEY=VALUE, e.g. run.duration_s=0.1");
    const std::string_view key_text = trim(key_equals_value.substr(0, equals));
    const std::string_view rhs = trim(key_equals_value.substr(equals + 1));

    std::vector<PathStep> steps;
    try {
        steps = parse_key_path(key_text);
    } catch (const std::invalid_argument& e) {
        fail(key_equals_value, e.what());
    }

    // Walk to the container that holds the last step, creating what is
    // missing; `node` is always a table before a key step and an array
    // before an index step.
    toml::node* node = &root;
    for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
        const PathStep& step = steps[k];
        const bool want_array = steps[k + 1].is_index();
        const std::string so_far = format_key_path({steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(k + 1)});
        toml::node* child = nullptr;
        if (step.is_index()) {
            toml::array& array = *node->as_array();
            if (step.index > array.size())
                fail(key_equals_value, "index " + std::to_string(step.index) + " is out of range: the array has " +
                                           std::to_string(array.size()) + " entries");
            if (step.index == array.size()) push_container(array, want_array);
            child = array.get(step.index);
        } else {
            toml::table& table = *node->as_table();
            if (!table.contains(step.key)) insert_container(table, step.key, want_array);
            child = table.get(step.key);
        }
        const bool fits = want_array ? child->is_array() : child->is_table();
        if (!fits)
            fail(key_equals_value,
                 "'" + so_far + "' holds " + describe_node(*child) + ", not " + (want_array ? "an array" : "a table"));
        node = child;
    }

    toml::table parsed = parse_value(rhs);
    toml::node& value = *parsed.get("v");
    const PathStep& last = steps.back();
    if (last.is_index()) {
        toml::array& array = *node->as_array();
        if (last.index > array.size())
            fail(key_equals_value, "index " + std::to_string(last.index) + " is out of range: the array has " +
                                       std::to_string(array.size()) + " entries");
        store(array, last.index, value);
    } else {
        store(*node->as_table(), last.key, value);
    }
    return format_key_path(steps);
}

std::set<std::string> apply_overrides(toml::table& root, const std::vector<std::string>& overrides) {
    std::set<std::string> paths;
    std::vector<std::string> failures;
    for (const auto& text : overrides) {
        try {
            paths.insert(apply_override(root, text));
        } catch (const ScenarioError& e) {
            failures.insert(failures.end(), e.messages.begin(), e.messages.end());
        }
    }
    if (!failures.empty()) throw ScenarioError(std::move(failures));
    return paths;
}

}  // namespace soilbin
