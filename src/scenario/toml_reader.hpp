#pragma once
// TomlReader: reads typed values out of a parsed TOML table by key path,
// remembers which keys were read and collects errors instead of throwing, so
// that one pass over a scenario reports every problem in it at once.
//
// Key paths are dotted bare keys with optional array indices, relative to the
// root table: "contact.kn_N_per_m", "tools[1].motion.frequency_Hz".
//
// Every message starts with a location: "FILE:LINE: " for a value read from
// the file, "FILE (from --set): " for a value that a --set override put there,
// and "FILE: " where there is no line (a missing key, say).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "geometry/vec2.hpp"

namespace soilbin {

// The source name that apply_override gives the values it parses. A node
// moved from there keeps it, so the reader also says "(from --set)" for it
// when no set of overridden paths was passed.
inline constexpr std::string_view kOverrideSourceName = "--set";

// One step of a key path: a table key, or (key empty) an array index.
struct PathStep {
    std::string key;
    std::size_t index = 0;
    bool is_index() const { return key.empty(); }
};

// "tools[1].motion" -> {tools, [1], motion}. Keys are TOML bare keys
// (A-Z a-z 0-9 _ -). Throws std::invalid_argument on bad syntax.
std::vector<PathStep> parse_key_path(std::string_view path);
// The inverse of parse_key_path: the canonical spelling of a path.
std::string format_key_path(const std::vector<PathStep>& steps);

// The shortest text that reads back as `v`, the exponent without leading
// zeros: 0.1 -> "0.1", 5e-4 -> "5e-4". Mostly what the user wrote.
std::string number_text(double v);

// "string \"abc\"", "integer 5", "array [1, 0.5]": what a message says it found.
std::string describe_node(const toml::node& node);

std::size_t levenshtein_distance(std::string_view a, std::string_view b);
// The candidate nearest to `name`, if within `max_distance` edits (and closer
// than rewriting the whole name, so that short names do not match anything).
std::optional<std::string> nearest_name(std::string_view name, const std::set<std::string>& candidates,
                                        std::size_t max_distance = 3);

enum class Presence { optional, required };

class TomlReader {
public:
    // Keeps a reference to `root`, which must outlive the reader. `file` is
    // only used in messages; `overridden_paths` are the canonical
    // paths that --set overrides wrote (values at or below them say "(from --set)").
    TomlReader(const toml::table& root, std::filesystem::path file, std::set<std::string> overridden_paths = {});

    // Typed getters. `hint` says what the key means and its unit, e.g.
    // "N/m, normal spring in compression"; it appears in "expected a number
    // (hint), got ..." and "missing required key 'k' (hint)". Each returns
    // nullopt when the key is absent (an error only if required) or has the
    // wrong type (always an error). Integers are accepted where a number is
    // expected; numbers must be finite.
    std::optional<double> number(std::string_view path, std::string_view hint, Presence presence = Presence::required);
    std::optional<std::int64_t> integer(std::string_view path, std::string_view hint,
                                        Presence presence = Presence::required);
    std::optional<std::string> string(std::string_view path, std::string_view hint,
                                      Presence presence = Presence::required);
    std::optional<std::vector<double>> number_array(std::string_view path, std::string_view hint,
                                                    Presence presence = Presence::required);
    // A point given as [x, y].
    std::optional<Vec2> vec2(std::string_view path, std::string_view hint, Presence presence = Presence::required);
    // A list of points given as [[x, y], [x, y], ...].
    std::optional<std::vector<Vec2>> vec2_array(std::string_view path, std::string_view hint,
                                                Presence presence = Presence::required);
    // One of `choices`; a wrong value gets "did you mean" the nearest choice.
    std::optional<std::string> choice(std::string_view path, std::string_view hint,
                                      const std::vector<std::string>& choices, Presence presence = Presence::required);

    // Subtables. table() is true when the key holds a table; table_array()
    // returns how many tables an array of tables ([[tools]]) holds (0 when
    // absent or wrong). A missing or mistyped table is reported once, and the
    // "missing required key" errors for keys inside it are then left out.
    bool table(std::string_view path, std::string_view hint, Presence presence = Presence::optional);
    std::size_t table_array(std::string_view path, std::string_view hint, Presence presence = Presence::optional);

    bool has(std::string_view path) const;
    // Counts a key as read without reading it: a key that the schema allows
    // but this context ignores (an arc's radius_m in a polygon shape), so that
    // it is not reported as unknown.
    void mark_read(std::string_view path);

    // An error located at the node at `path` (its line, or "(from --set)").
    void error_at(std::string_view path, std::string_view message);
    // An error located at the file only.
    void error(std::string_view message);
    // "FILE:LINE", "FILE (from --set)" or "FILE" for the node at `path`.
    std::string location(std::string_view path) const;
    bool is_overridden(std::string_view path) const;

    // Adds "unknown key 'a.b' (did you mean 'a.c'?)" for every key in the
    // table that no getter asked for. Call once, after reading everything.
    void report_unknown_keys();

    const std::vector<std::string>& errors() const { return errors_; }
    bool ok() const { return errors_.empty(); }

private:
    const toml::node* find(std::string_view path) const;
    // Finds the node and marks the path as read; reports a missing required
    // key. Returns nullptr when absent.
    const toml::node* lookup(std::string_view path, std::string_view hint, Presence presence);
    void remember_read(const std::vector<PathStep>& steps, bool is_container);
    void type_error(std::string_view path, std::string_view expected, std::string_view hint, const toml::node& found);
    bool below_reported_container(std::string_view path) const;
    void report_unknown_in(const toml::table& table, const std::string& path);

    const toml::table& root_;
    std::filesystem::path file_;
    std::set<std::string> overridden_;
    // parent path -> child key -> whether the child was read as a container
    // (a table or array of tables that report_unknown_keys descends into).
    std::map<std::string, std::map<std::string, bool>> read_;
    std::set<std::string> reported_containers_;  // missing or mistyped tables
    std::vector<std::string> errors_;
};

}  // namespace soilbin
