#include "sweep/sweep_plan.hpp"

#include <set>
#include <stdexcept>

#include "scenario/load_scenario.hpp"

namespace soilbin::sweep {

namespace {

constexpr const char* kSeedKey = "run.seed";

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// A folder name that any file system takes: letters, digits and . = + - kept.
std::string folder_safe(const std::string& text) {
    std::string out;
    for (const char c : text) {
        const bool kept = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                          c == '=' || c == '+' || c == '-';
        out += kept ? c : '_';
    }
    return out;
}

std::string point_id(std::size_t index, std::size_t width, const Point& p) {
    std::string number = std::to_string(index);
    std::string id = std::string(width > number.size() ? width - number.size() : 0, '0') + number;
    for (const auto& [key, value] : p.settings) {
        id += '_';  // appended piecewise: GCC 12 warns (falsely, -Wrestrict) on "_" + std::string
        id += folder_safe(key + "=" + value);
    }
    constexpr std::size_t kLongest = 120;  // well inside any file system's name limit
    return id.size() > kLongest ? id.substr(0, kLongest) : id;
}

[[noreturn]] void throw_refusal(const std::vector<std::string>& problems) {
    std::string text = "sweep refused, nothing run:";
    for (const std::string& p : problems) text += "\n  " + p;
    throw std::invalid_argument(text);
}

}  // namespace

Axis parse_axis(const std::string& vary) {
    const auto equals = vary.find('=');
    if (equals == std::string::npos || trim(vary.substr(0, equals)).empty())
        throw std::invalid_argument("--vary '" + vary + "': expected KEY=V1,V2,...");
    Axis axis{trim(vary.substr(0, equals)), {}};
    if (trim(vary.substr(equals + 1)).empty())
        throw std::invalid_argument("--vary " + axis.key + ": an empty list of values");
    int depth = 0;
    char quote = 0;
    std::string value;
    const auto close_value = [&] {
        axis.values.push_back(trim(value));
        value.clear();
    };
    for (const char c : vary.substr(equals + 1)) {
        if (quote) {
            if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '[' || c == '{') {
            ++depth;
        } else if (c == ']' || c == '}') {
            --depth;
        } else if (c == ',' && depth == 0) {
            close_value();
            continue;
        }
        value += c;
    }
    close_value();
    for (const std::string& v : axis.values)
        if (v.empty()) throw std::invalid_argument("--vary '" + vary + "': an empty value in the list");
    return axis;
}

std::string Point::settings_text() const {
    std::string text;
    for (const auto& [key, value] : settings) text += (text.empty() ? "" : ", ") + key + "=" + value;
    return text;
}

std::vector<std::string> Plan::overrides(const Point& p) const {
    std::vector<std::string> all = request.sets;
    for (const auto& [key, value] : p.settings) all.push_back(key + "=" + value);
    return all;
}

nlohmann::json Plan::identity() const {
    nlohmann::json axes_json = nlohmann::json::array();
    for (const Axis& a : axes) axes_json.push_back({{"key", a.key}, {"values", a.values}});
    return {{"scenario", std::filesystem::absolute(request.scenario).lexically_normal().string()},
            {"sets", request.sets},
            {"vary", axes_json}};
}

Plan make_plan(const PlanRequest& request) {
    Plan plan;
    plan.request = request;
    std::vector<std::string> problems;
    std::set<std::string> keys;
    bool seed_varied = false;
    for (const std::string& vary : request.vary) {
        try {
            Axis axis = parse_axis(vary);
            if (!keys.insert(axis.key).second) problems.push_back("--vary " + axis.key + ": varied twice");
            seed_varied |= axis.key == kSeedKey;
            plan.axes.push_back(std::move(axis));
        } catch (const std::invalid_argument& e) {
            problems.push_back(e.what());
        }
    }
    if (seed_varied && request.seeds_given)
        problems.push_back("--seeds and --vary run.seed both choose the seeds: give one");
    if (request.seeds < 1) problems.push_back("--seeds " + std::to_string(request.seeds) + ": expected 1 or more");
    if (!seed_varied) {
        Axis seeds{kSeedKey, {}};
        for (int k = 1; k <= std::max(1, request.seeds); ++k) seeds.values.push_back(std::to_string(k));
        plan.axes.push_back(std::move(seeds));
    } else {  // the seeds innermost, as if given by --seeds
        for (std::size_t a = 0; a + 1 < plan.axes.size(); ++a)
            if (plan.axes[a].key == kSeedKey) std::swap(plan.axes[a], plan.axes.back());
    }
    std::size_t total = 1;
    for (const Axis& a : plan.axes) total *= a.values.size();
    if (total > kLargeGrid && !request.allow_large)
        problems.push_back("the grid has " + std::to_string(total) + " points, over " + std::to_string(kLargeGrid) +
                           ": give --yes to run it");
    if (!problems.empty()) throw_refusal(problems);  // no grid to check point by point

    const std::size_t seeds = plan.axes.back().values.size();
    plan.grid_points = total / seeds;
    const std::size_t width = std::to_string(total - 1).size();
    for (std::size_t index = 0; index < total; ++index) {
        Point p;
        p.index = index;
        p.grid_point = index / seeds;
        std::size_t rest = index, stride = total;
        for (const Axis& a : plan.axes) {
            stride /= a.values.size();
            p.settings.emplace_back(a.key, a.values[rest / stride]);
            rest %= stride;
        }
        p.id = point_id(index, width, p);
        plan.points.push_back(std::move(p));
    }

    // Every point as the loader would take it; one message once, with the first point that gave it.
    const std::string text = read_scenario_text(request.scenario);
    std::set<std::string> seen;
    for (const Point& p : plan.points) {
        if (request.only_point && *request.only_point != p.index) continue;
        try {
            load_scenario_from_string(text, request.scenario, plan.overrides(p));
        } catch (const ScenarioError& e) {
            for (const std::string& m : e.messages)
                if (seen.insert(m).second) problems.push_back(m + "   [point " + p.id + ": " + p.settings_text() + "]");
        }
    }
    if (!problems.empty()) throw_refusal(problems);
    return plan;
}

}  // namespace soilbin::sweep
