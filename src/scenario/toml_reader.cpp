#include "scenario/toml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace soilbin {

namespace {

bool is_bare_key_char(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string_view type_name(toml::node_type type) {
    switch (type) {
        case toml::node_type::table: return "table";
        case toml::node_type::array: return "array";
        case toml::node_type::string: return "string";
        case toml::node_type::integer: return "integer";
        case toml::node_type::floating_point: return "floating-point";
        case toml::node_type::boolean: return "boolean";
        case toml::node_type::date: return "date";
        case toml::node_type::time: return "time";
        case toml::node_type::date_time: return "date-time";
        case toml::node_type::none: break;
    }
    return "nothing";
}

// "a" + "b" -> "a.b"; "" + "b" -> "b".
std::string child_path(const std::string& parent, std::string_view key) {
    return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string index_path(const std::string& parent, std::size_t index) {
    std::string out = parent;  // appended piecewise: GCC 12 warns (falsely, -Wrestrict) on "[" + to_string(...)
    out += '[';
    out += std::to_string(index);
    out += ']';
    return out;
}

// True when `path` is `ancestor` itself or lies below it.
bool is_at_or_below(std::string_view path, std::string_view ancestor) {
    if (!path.starts_with(ancestor)) return false;
    if (path.size() == ancestor.size()) return true;
    const char next = path[ancestor.size()];
    return next == '.' || next == '[';
}

bool is_strictly_below(std::string_view path, std::string_view ancestor) {
    return path.size() > ancestor.size() && is_at_or_below(path, ancestor);
}

std::optional<double> as_number(const toml::node& node) {
    if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
    if (const auto* f = node.as_floating_point()) return f->get();
    return std::nullopt;
}

std::optional<Vec2> as_vec2(const toml::node& node) {
    const auto* arr = node.as_array();
    if (!arr || arr->size() != 2) return std::nullopt;
    const auto x = as_number(*arr->get(0));
    const auto y = as_number(*arr->get(1));
    if (!x || !y) return std::nullopt;
    return Vec2{*x, *y};
}

bool is_finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// A string as a TOML basic string: "abc" (toml++ itself would print 'abc').
std::string basic_string_text(std::string_view s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n')
            out += "\\n";
        else if (c == '\t')
            out += "\\t";
        else
            out += c;
    }
    return out + "\"";
}

std::string quoted_list(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& item : items) out += (out.empty() ? "\"" : ", \"") + item + "\"";
    return out;
}

}  // namespace

std::vector<PathStep> parse_key_path(std::string_view path) {
    auto fail = [path](std::string_view why) {
        throw std::invalid_argument("bad key path '" + std::string(path) + "': " + std::string(why));
    };
    std::vector<PathStep> steps;
    std::size_t i = 0;
    while (true) {
        const std::size_t key_start = i;
        while (i < path.size() && is_bare_key_char(path[i])) ++i;
        if (i == key_start) fail("expected a key name at position " + std::to_string(i));
        steps.push_back({std::string(path.substr(key_start, i - key_start)), 0});

        while (i < path.size() && path[i] == '[') {
            const std::size_t digits_start = ++i;
            while (i < path.size() && is_digit(path[i])) ++i;
            if (i == digits_start || i >= path.size() || path[i] != ']') fail("expected [index]");
            std::size_t index = 0;
            const auto [end, ec] = std::from_chars(path.data() + digits_start, path.data() + i, index);
            if (ec != std::errc{} || end != path.data() + i) fail("index out of range");
            steps.push_back({"", index});
            ++i;  // past ']'
        }
        if (i == path.size()) break;
        if (path[i] != '.') fail("expected '.' or '[' at position " + std::to_string(i));
        ++i;
    }
    return steps;
}

std::string format_key_path(const std::vector<PathStep>& steps) {
    std::string out;
    for (const auto& step : steps) {
        if (step.is_index())
            out = index_path(out, step.index);
        else
            out = child_path(out, step.key);
    }
    return out;
}

std::string number_text(double v) {
    char buf[64];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    if (ec != std::errc{}) return "?";
    std::string text(buf, end);
    const auto e = text.find('e');
    if (e == std::string::npos) return text;
    std::size_t digits = e + 1;
    if (digits < text.size() && (text[digits] == '-' || text[digits] == '+')) ++digits;
    const auto first_nonzero = text.find_first_not_of('0', digits);
    text.erase(digits, (first_nonzero == std::string::npos ? text.size() - 1 : first_nonzero) - digits);
    return text;
}

namespace {

// A value on one line, numbers as short as they round-trip (toml++'s own
// printer writes 0.1 as 0.10000000000000001).
std::string value_text(const toml::node& node) {
    if (const auto* s = node.as_string()) return basic_string_text(s->get());
    if (const auto* i = node.as_integer()) return std::to_string(i->get());
    if (const auto* f = node.as_floating_point()) return number_text(f->get());
    if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
    if (node.is_table()) return "{...}";
    if (const auto* arr = node.as_array()) {
        std::string out = "[";
        for (std::size_t i = 0; i < arr->size(); ++i) out += (i ? ", " : "") + value_text(*arr->get(i));
        return out + "]";
    }
    std::ostringstream os;  // dates and times
    node.visit([&os](const auto& n) { os << n; });
    return os.str();
}

}  // namespace

std::string describe_node(const toml::node& node) {
    std::string out(type_name(node.type()));
    if (node.is_table()) return out;  // a table's contents say nothing useful on one line
    std::string text = value_text(node);
    constexpr std::size_t kMaxChars = 60;
    if (text.size() > kMaxChars) text = text.substr(0, kMaxChars) + "...";
    return out + " " + text;
}

std::size_t levenshtein_distance(std::string_view a, std::string_view b) {
    // Two rows of the classic dynamic programme: previous[j] is the distance
    // between the first i-1 characters of a and the first j of b.
    std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
        }
        std::swap(previous, current);
    }
    return previous[b.size()];
}

std::optional<std::string> nearest_name(std::string_view name, const std::set<std::string>& candidates,
                                        std::size_t max_distance) {
    std::optional<std::string> best;
    std::size_t best_distance = max_distance + 1;
    for (const auto& candidate : candidates) {
        const std::size_t d = levenshtein_distance(name, candidate);
        if (d < best_distance) {
            best_distance = d;
            best = candidate;
        }
    }
    // A distance equal to the name's length means nothing of it was kept.
    if (best && best_distance >= name.size()) return std::nullopt;
    return best;
}

TomlReader::TomlReader(const toml::table& root, std::filesystem::path file, std::set<std::string> overridden_paths)
    : root_(root), file_(std::move(file)), overridden_(std::move(overridden_paths)) {}

const toml::node* TomlReader::find(std::string_view path) const {
    std::vector<PathStep> steps;
    try {
        steps = parse_key_path(path);
    } catch (const std::invalid_argument&) {
        return nullptr;  // a key that needs quoting, seen only by report_unknown_keys
    }
    const toml::node* node = &root_;
    for (const auto& step : steps) {
        if (step.is_index()) {
            const auto* arr = node->as_array();
            if (!arr || step.index >= arr->size()) return nullptr;
            node = arr->get(step.index);
        } else {
            const auto* tbl = node->as_table();
            if (!tbl) return nullptr;
            node = tbl->get(step.key);
            if (!node) return nullptr;
        }
    }
    return node;
}

bool TomlReader::has(std::string_view path) const { return find(path) != nullptr; }

void TomlReader::remember_read(const std::vector<PathStep>& steps, bool is_container) {
    std::string parent;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const auto& step = steps[k];
        if (step.is_index()) {
            parent = index_path(parent, step.index);
            continue;
        }
        const bool container = (k + 1 < steps.size()) || is_container;
        bool& known_as_container = read_[parent][step.key];
        known_as_container = known_as_container || container;
        parent = child_path(parent, step.key);
    }
}

void TomlReader::mark_read(std::string_view path) { remember_read(parse_key_path(path), false); }

bool TomlReader::is_overridden(std::string_view path) const {
    return std::any_of(overridden_.begin(), overridden_.end(),
                       [path](const std::string& p) { return is_at_or_below(path, p); });
}

bool TomlReader::below_reported_container(std::string_view path) const {
    return std::any_of(reported_containers_.begin(), reported_containers_.end(),
                       [path](const std::string& c) { return is_strictly_below(path, c); });
}

std::string TomlReader::location(std::string_view path) const {
    const std::string file = file_.string();
    const toml::node* node = find(path);
    const bool from_override =
        is_overridden(path) || (node && node->source().path && *node->source().path == kOverrideSourceName);
    if (from_override) return file + " (from --set)";
    if (node && node->source().begin.line > 0) return file + ":" + std::to_string(node->source().begin.line);
    return file;
}

void TomlReader::error_at(std::string_view path, std::string_view message) {
    errors_.push_back(location(path) + ": " + std::string(message));
}

void TomlReader::error(std::string_view message) { errors_.push_back(file_.string() + ": " + std::string(message)); }

void TomlReader::type_error(std::string_view path, std::string_view expected, std::string_view hint,
                            const toml::node& found) {
    std::string message = std::string(path) + ": expected " + std::string(expected);
    if (!hint.empty()) message += " (" + std::string(hint) + ")";
    error_at(path, message + ", got " + describe_node(found));
}

const toml::node* TomlReader::lookup(std::string_view path, std::string_view hint, Presence presence) {
    remember_read(parse_key_path(path), false);
    const toml::node* node = find(path);
    if (!node && presence == Presence::required && !below_reported_container(path)) {
        error("missing required key '" + std::string(path) + "' (" + std::string(hint) + ")");
    }
    return node;
}

std::optional<double> TomlReader::number(std::string_view path, std::string_view hint, Presence presence) {
    const toml::node* node = lookup(path, hint, presence);
    if (!node) return std::nullopt;
    const auto value = as_number(*node);
    if (!value) {
        type_error(path, "a number", hint, *node);
        return std::nullopt;
    }
    if (!std::isfinite(*value)) {
        type_error(path, "a finite number", hint, *node);
        return std::nullopt;
    }
    return value;
}

std::optional<std::int64_t> TomlReader::integer(std::string_view path, std::string_view hint, Presence presence) {
    const toml::node* node = lookup(path, hint, presence);
    if (!node) return std::nullopt;
    if (const auto* i = node->as_integer()) return i->get();
    type_error(path, "an integer", hint, *node);
    return std::nullopt;
}

std::optional<std::string> TomlReader::string(std::string_view path, std::string_view hint, Presence presence) {
    const toml::node* node = lookup(path, hint, presence);
    if (!node) return std::nullopt;
    if (const auto* s = node->as_string()) return s->get();
    type_error(path, "a string", hint, *node);
    return std::nullopt;
}

std::optional<std::vector<double>> TomlReader::number_array(std::string_view path, std::string_view hint,
                                                            Presence presence) {
    const toml::node* node = lookup(path, hint, presence);
    if (!node) return std::nullopt;
    const auto* arr = node->as_array();
    if (!arr) {
        type_error(path, "an array of numbers", hint, *node);
        return std::nullopt;
    }
    std::vector<double> values;
    bool all_good = true;
    for (std::size_t i = 0; i < arr->size(); ++i) {
        const auto value = as_number(*arr->get(i));
        if (value && std::isfinite(*value)) {
            values.push_back(*value);
        } else {
            type_error(index_path(std::string(path), i), "a finite number", hint, *arr->get(i));
            all_good = false;
        }
    }
    if (!all_good) return std::nullopt;
    return values;
}

std::optional<Vec2> TomlReader::vec2(std::string_view path, std::string_view hint, Presence presence) {
    const toml::node* node = lookup(path, hint, presence);
    if (!node) return std::nullopt;
    const auto value = as_vec2(*node);
    if (!value || !is_finite(*value)) {
        type_error(path, "a point [x, y] of two finite numbers", hint, *node);
        return std::nullopt;
    }
    return value;
}

std::optional<std::vector<Vec2>> TomlReader::vec2_array(std::string_view path, std::string_view hint,
                                                        Presence presence) {
    const toml::node* node = lookup(path, hint, presence);
    if (!node) return std::nullopt;
    const auto* arr = node->as_array();
    if (!arr) {
        type_error(path, "an array of points [[x, y], ...]", hint, *node);
        return std::nullopt;
    }
    std::vector<Vec2> points;
    bool all_good = true;
    for (std::size_t i = 0; i < arr->size(); ++i) {
        const auto point = as_vec2(*arr->get(i));
        if (point && is_finite(*point)) {
            points.push_back(*point);
        } else {
            type_error(index_path(std::string(path), i), "a point [x, y] of two finite numbers", hint, *arr->get(i));
            all_good = false;
        }
    }
    if (!all_good) return std::nullopt;
    return points;
}

std::optional<std::string> TomlReader::choice(std::string_view path, std::string_view hint,
                                              const std::vector<std::string>& choices, Presence presence) {
    auto value = string(path, hint, presence);
    if (!value) return std::nullopt;
    if (std::find(choices.begin(), choices.end(), *value) != choices.end()) return value;
    std::string message =
        std::string(path) + " = " + basic_string_text(*value) + " is not one of " + quoted_list(choices);
    const std::set<std::string> candidates(choices.begin(), choices.end());
    if (const auto near = nearest_name(*value, candidates)) message += " (did you mean \"" + *near + "\"?)";
    error_at(path, message);
    return std::nullopt;
}

bool TomlReader::table(std::string_view path, std::string_view hint, Presence presence) {
    remember_read(parse_key_path(path), true);
    const toml::node* node = find(path);
    if (!node) {
        if (presence == Presence::required && !below_reported_container(path)) {
            error("missing required table [" + std::string(path) + "] (" + std::string(hint) + ")");
            reported_containers_.insert(std::string(path));
        }
        return false;
    }
    if (!node->is_table()) {
        type_error(path, "a table", hint, *node);
        reported_containers_.insert(std::string(path));
        return false;
    }
    return true;
}

std::size_t TomlReader::table_array(std::string_view path, std::string_view hint, Presence presence) {
    remember_read(parse_key_path(path), true);
    const toml::node* node = find(path);
    if (!node) {
        if (presence == Presence::required && !below_reported_container(path)) {
            error("missing required key '" + std::string(path) + "' (" + std::string(hint) + ")");
            reported_containers_.insert(std::string(path));
        }
        return 0;
    }
    const auto* arr = node->as_array();
    if (!arr) {
        type_error(path, "an array of tables", hint, *node);
        reported_containers_.insert(std::string(path));
        return 0;
    }
    for (std::size_t i = 0; i < arr->size(); ++i) {
        if (!arr->get(i)->is_table()) {
            type_error(index_path(std::string(path), i), "a table", hint, *arr->get(i));
            reported_containers_.insert(std::string(path));
            return 0;
        }
    }
    return arr->size();
}

void TomlReader::report_unknown_keys() { report_unknown_in(root_, ""); }

void TomlReader::report_unknown_in(const toml::table& table, const std::string& path) {
    static const std::map<std::string, bool> kNothingRead;
    const auto found = read_.find(path);
    const auto& known = found == read_.end() ? kNothingRead : found->second;

    for (const auto& [key, node] : table) {
        const std::string full = child_path(path, key.str());
        const auto it = known.find(std::string(key.str()));
        if (it == known.end()) {
            std::set<std::string> candidates;
            for (const auto& [name, is_container] : known) candidates.insert(name);
            std::string message = "unknown key '" + full + "'";
            if (const auto near = nearest_name(key.str(), candidates))
                message += " (did you mean '" + child_path(path, *near) + "'?)";
            // The key's own position is where the user typed it; fall back
            // to the value's for keys that toml++ gave no position.
            std::string where = location(full);
            if (!is_overridden(full) && key.source().begin.line > 0)
                where = file_.string() + ":" + std::to_string(key.source().begin.line);
            errors_.push_back(where + ": " + message);
            continue;
        }
        if (!it->second) continue;  // a value, read whole
        if (const auto* sub = node.as_table()) {
            report_unknown_in(*sub, full);
        } else if (const auto* arr = node.as_array()) {
            for (std::size_t i = 0; i < arr->size(); ++i)
                if (const auto* element = arr->get(i)->as_table()) report_unknown_in(*element, index_path(full, i));
        }
    }
}

}  // namespace soilbin
