#include "calibrate/calibration_plan.hpp"

#include <cmath>
#include <stdexcept>

#include <toml++/toml.h>

#include "scenario/load_scenario.hpp"
#include "scenario/toml_reader.hpp"

namespace soilbin::calibrate {

namespace fs = std::filesystem;

namespace {

using P = Presence;

Target read_target(TomlReader& r, const toml::table& root, std::size_t i, const fs::path& folder) {
    const std::string p = "targets[" + std::to_string(i) + "]";
    Target t;
    if (const auto scenario = r.string(p + ".scenario",
                                       "the scenario file whose run gives the number, relative to "
                                       "this file")) {
        t.scenario = (fs::path(*scenario).is_absolute() ? fs::path(*scenario) : folder / *scenario).lexically_normal();
        std::error_code ec;
        if (!fs::is_regular_file(t.scenario, ec))
            r.error_at(p + ".scenario", p + ".scenario = \"" + *scenario + "\": no such scenario file (looked for " +
                                            t.scenario.string() + ")");
    }
    t.path = r.string(p + ".path", "a number in the run's summary.json: lab.friction_angle_deg").value_or("");
    if (!t.path.empty()) {
        try {
            parse_key_path(t.path);
        } catch (const std::invalid_argument& e) {
            r.error_at(p + ".path", p + ".path = \"" + t.path + "\": " + e.what());
        }
    }
    t.value = r.number(p + ".value", "the value the number should take, in its unit").value_or(0.0);
    t.tolerance = r.number(p + ".tolerance", "> 0, in the number's unit: reached within it").value_or(1.0);
    if (!(t.tolerance > 0.0))
        r.error_at(p + ".tolerance", p + ".tolerance = " + number_text(t.tolerance) + " must be > 0");
    const std::string set_key = p + ".set";
    if (r.has(set_key)) {
        r.mark_read(set_key);
        const toml::array* sets = root["targets"][i]["set"].as_array();
        if (!sets) r.error_at(set_key, set_key + ": expected an array of \"KEY=VALUE\" strings, as --set takes them");
        for (std::size_t k = 0; sets && k < sets->size(); ++k) {
            if (const auto text = (*sets)[k].value<std::string>())
                t.sets.push_back(*text);
            else
                r.error_at(set_key, set_key + "[" + std::to_string(k) + "]: expected a \"KEY=VALUE\" string");
        }
    }
    return t;
}

Parameter read_parameter(TomlReader& r, std::size_t i) {
    const std::string p = "parameters[" + std::to_string(i) + "]";
    Parameter q;
    q.key = r.string(p + ".key", "a scenario key, as --set takes it: contact.cohesion_N").value_or("");
    q.lower = r.number(p + ".lower", "the lowest value searched").value_or(0.0);
    q.upper = r.number(p + ".upper", "the highest value searched").value_or(0.0);
    q.start = r.number(p + ".start", "where the search starts, within the bounds").value_or(0.0);
    if (const auto scale = r.choice(p + ".scale", "how the key is searched", {"linear", "log"}, P::optional))
        q.log_scale = *scale == "log";
    if (!(q.lower < q.upper))
        r.error_at(p + ".upper",
                   p + ": lower = " + number_text(q.lower) + " must be below upper = " + number_text(q.upper));
    else if (!(q.start >= q.lower && q.start <= q.upper))
        r.error_at(p + ".start", p + ".start = " + number_text(q.start) + " must lie within [" + number_text(q.lower) +
                                     ", " + number_text(q.upper) + "]");
    if (q.log_scale && !(q.lower > 0.0))
        r.error_at(p + ".lower", p + ": scale = \"log\" needs lower > 0, not " + number_text(q.lower));
    return q;
}

// Each target's scenario at each parameter's bounds, the others at their
// starts: a bound the scenario refuses is named with the entry that set it.
void check_bounds(const CalibrationPlan& plan, std::vector<std::string>& errors) {
    std::vector<double> starts;
    for (const Parameter& q : plan.parameters) starts.push_back(q.start);
    for (std::size_t t = 0; t < plan.targets.size(); ++t) {
        const Target& target = plan.targets[t];
        if (!fs::is_regular_file(target.scenario)) continue;
        for (std::size_t k = 0; k <= plan.parameters.size(); ++k) {
            for (const bool upper : {false, true}) {
                if (k == plan.parameters.size() && upper) continue;
                std::vector<double> values = starts;
                std::string which = "the starts";
                if (k < plan.parameters.size()) {
                    values[k] = upper ? plan.parameters[k].upper : plan.parameters[k].lower;
                    which = "parameters[" + std::to_string(k) + "]." + (upper ? "upper" : "lower") + " = " +
                            number_text(values[k]);
                }
                std::vector<std::string> overrides = target.sets;
                for (const std::string& o : parameter_overrides(plan, values)) overrides.push_back(o);
                try {
                    load_scenario(target.scenario, overrides);
                } catch (const ScenarioError& e) {
                    errors.push_back(plan.file.string() + ": targets[" + std::to_string(t) + "]'s scenario refuses " +
                                     which + ":\n  " + e.messages.front());
                    return;
                } catch (const std::invalid_argument& e) {
                    errors.push_back(plan.file.string() + ": targets[" + std::to_string(t) + "]: " + which + ": " +
                                     e.what());
                    return;
                }
            }
        }
    }
}

}  // namespace

std::string Target::label() const { return path + " of " + scenario.filename().string(); }

const char* optimizer_name(Optimizer optimizer) {
    switch (optimizer) {
        case Optimizer::bobyqa: return "bobyqa";
        case Optimizer::cobyla: return "cobyla";
        case Optimizer::sbplx: return "sbplx";
    }
    return "?";
}

nlohmann::json CalibrationPlan::identity() const {
    nlohmann::json targets_json = nlohmann::json::array(), parameters_json = nlohmann::json::array();
    for (const Target& t : targets)
        targets_json.push_back({{"scenario", t.scenario.string()},
                                {"sets", t.sets},
                                {"path", t.path},
                                {"value", t.value},
                                {"tolerance", t.tolerance}});
    for (const Parameter& q : parameters)
        parameters_json.push_back(
            {{"key", q.key}, {"lower", q.lower}, {"upper", q.upper}, {"start", q.start}, {"log", q.log_scale}});
    return {{"targets", targets_json},
            {"parameters", parameters_json},
            {"seeds", seeds},
            {"optimizer", optimizer_name(optimizer)},
            {"parameter_tolerance", parameter_tolerance}};
}

std::vector<std::string> parameter_overrides(const CalibrationPlan& plan, const std::vector<double>& values) {
    std::vector<std::string> overrides;
    for (std::size_t k = 0; k < plan.parameters.size(); ++k)
        overrides.push_back(plan.parameters[k].key + "=" + number_text(values[k]));
    return overrides;
}

CalibrationPlan load_calibration(const fs::path& file) {
    std::error_code ec;
    if (fs::is_directory(file, ec))
        throw std::invalid_argument(file.string() + ": is a directory, not a calibration file");
    if (!fs::is_regular_file(file, ec)) throw std::invalid_argument(file.string() + ": no such calibration file");
    toml::table table;
    try {
        table = toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
        throw std::invalid_argument(file.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                                    std::string(e.description()));
    }
    CalibrationPlan plan;
    plan.file = fs::absolute(file).lexically_normal();
    const fs::path folder = plan.file.parent_path();
    TomlReader r(table, file);
    plan.name = r.string("name", "the calibration's name; results go to results/<name>/").value_or("");
    if (const auto seeds = r.integer("seeds", "runs per evaluation, >= 1: run.seed = 1..seeds", P::optional)) {
        if (*seeds < 1) r.error_at("seeds", "seeds = " + std::to_string(*seeds) + " must be >= 1");
        plan.seeds = static_cast<int>(std::max<std::int64_t>(1, *seeds));
    }
    if (const auto o =
            r.choice("optimizer", "an NLopt derivative-free method", {"bobyqa", "cobyla", "sbplx"}, P::optional))
        plan.optimizer = *o == "cobyla" ? Optimizer::cobyla : *o == "sbplx" ? Optimizer::sbplx : Optimizer::bobyqa;
    if (const auto m = r.integer("max_evaluations", "the most evaluations, >= 1", P::optional)) {
        if (*m < 1) r.error_at("max_evaluations", "max_evaluations = " + std::to_string(*m) + " must be >= 1");
        plan.max_evaluations = static_cast<int>(std::max<std::int64_t>(1, *m));
    }
    if (const auto tol = r.number("parameter_tolerance", "share of each range, in (0, 1)", P::optional)) {
        if (!(*tol > 0.0 && *tol < 1.0))
            r.error_at("parameter_tolerance", "parameter_tolerance = " + number_text(*tol) + " must be in (0, 1)");
        plan.parameter_tolerance = *tol;
    }
    if (const auto best =
            r.string("best_scenario", "the scenario best.toml is made from, relative to this file", P::optional)) {
        plan.best_scenario = (fs::path(*best).is_absolute() ? fs::path(*best) : folder / *best).lexically_normal();
        std::error_code ec;
        if (!fs::is_regular_file(plan.best_scenario, ec))
            r.error_at("best_scenario", "best_scenario = \"" + *best + "\": no such scenario file (looked for " +
                                            plan.best_scenario.string() + ")");
    }
    const std::size_t targets = r.table_array("targets", "[[targets]], one or more", P::required);
    for (std::size_t i = 0; i < targets; ++i) plan.targets.push_back(read_target(r, table, i, folder));
    const std::size_t parameters = r.table_array("parameters", "[[parameters]], one or more", P::required);
    for (std::size_t i = 0; i < parameters; ++i) plan.parameters.push_back(read_parameter(r, i));
    r.report_unknown_keys();
    std::vector<std::string> errors = r.errors();
    if (errors.empty()) check_bounds(plan, errors);
    if (plan.best_scenario.empty() && !plan.targets.empty()) plan.best_scenario = plan.targets.front().scenario;
    if (!errors.empty()) {
        std::string message = "invalid calibration:";
        for (const std::string& e : errors) message += "\n" + e;
        throw std::invalid_argument(message);
    }
    return plan;
}

}  // namespace soilbin::calibrate
