#include "calibrate/run_calibration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <stdexcept>

#include <nlopt.hpp>

#include "calibrate/calibration_outputs.hpp"
#include "observers/atomic_file.hpp"
#include "observers/wall_clock.hpp"
#include "scenario/toml_reader.hpp"
#include "sweep/run_sweep.hpp"
#include "sweep/sweep_folder.hpp"
#include "sweep/sweep_stats.hpp"

namespace soilbin::calibrate {

namespace fs = std::filesystem;

namespace {

// The search runs in u in [0, 1] per parameter (log10 of the value for a
// log-scale one), so that one step size and one tolerance suit them all.
double to_unit(const Parameter& q, double v) {
    if (q.log_scale) return (std::log10(v) - std::log10(q.lower)) / (std::log10(q.upper) - std::log10(q.lower));
    return (v - q.lower) / (q.upper - q.lower);
}
double from_unit(const Parameter& q, double u) {
    if (q.log_scale) return std::pow(10.0, std::log10(q.lower) + u * (std::log10(q.upper) - std::log10(q.lower)));
    return q.lower + u * (q.upper - q.lower);
}

nlopt::algorithm algorithm_of(Optimizer o) {
    switch (o) {
        case Optimizer::cobyla: return nlopt::LN_COBYLA;
        case Optimizer::sbplx: return nlopt::LN_SBPLX;
        case Optimizer::bobyqa: break;
    }
    return nlopt::LN_BOBYQA;
}

class Search {
public:
    Search(const CalibrationPlan& plan, const CalibrateOptions& options) : plan_(plan), options_(options) {}

    Evaluation evaluate(const std::vector<double>& values) {
        Evaluation e;
        e.parameters = values;
        const std::size_t k = result.evaluations.size();
        const fs::path folder = options_.out_dir / "evaluations" / std::to_string(k);
        for (std::size_t t = 0; t < plan_.targets.size(); ++t) e.targets.push_back(target_value(t, folder, values));
        for (std::size_t t = 0; t < plan_.targets.size(); ++t) {
            const double r = (e.targets[t].mean - plan_.targets[t].value) / plan_.targets[t].tolerance;
            e.objective += r * r;
        }
        result.evaluations.push_back(e);
        if (e.objective < result.evaluations[result.best].objective) result.best = k;
        write_calibration_outputs(plan_, options_.out_dir, result);
        if (!options_.quiet) {
            std::fprintf(stderr, "calibrate: evaluation %zu:", k);
            for (std::size_t q = 0; q < values.size(); ++q)
                std::fprintf(stderr, " %s=%s", plan_.parameters[q].key.c_str(), number_text(values[q]).c_str());
            std::fprintf(stderr, " -> objective %.4g (best %.4g, evaluation %zu)\n", e.objective,
                         result.evaluations[result.best].objective, result.best);
        }
        return e;
    }

    CalibrationResult result;

private:
    // The target's mean over the seeds, from its scenario's sweep in this
    // evaluation's folder (run unless done; shared by the targets that name
    // the same scenario with the same sets).
    TargetValue target_value(std::size_t t, const fs::path& folder, const std::vector<double>& values) {
        const Target& target = plan_.targets[t];
        sweep::PlanRequest request;
        request.scenario = target.scenario;
        request.seeds = plan_.seeds;
        request.seeds_given = true;
        request.sets = target.sets;
        for (const std::string& o : parameter_overrides(plan_, values)) request.sets.push_back(o);
        const sweep::Plan sweep_plan = sweep::make_plan(request);
        sweep::SweepOptions so;
        std::string stem = target.scenario.stem().string();
        for (std::size_t u = 0; u < t; ++u)
            if (plan_.targets[u].scenario == target.scenario && plan_.targets[u].sets != target.sets) {
                stem += "-" + std::to_string(t);  // the same scenario with other sets: a folder of its own
                break;
            }
        so.out_dir = folder / stem;
        so.engine = options_.engine;
        so.jobs = options_.jobs;
        so.threads = options_.threads;
        so.quiet = true;
        so.pictures = false;
        so.point_command = {
            "soilbin",       "sweep",   target.scenario.string(),   "--out", so.out_dir.string(), "--engine",
            options_.engine, "--seeds", std::to_string(plan_.seeds)};
        for (const std::string& o : request.sets) so.point_command.insert(so.point_command.end(), {"--set", o});
        try {
            sweep::claim_out_dir(sweep_plan, so);
        } catch (const std::invalid_argument&) {
            throw std::invalid_argument("--out " + options_.out_dir.string() +
                                        " holds evaluations of another search (" + so.out_dir.string() +
                                        " was run with other values): delete it, or choose another folder");
        }
        const std::size_t failed = sweep::run_sweep(sweep_plan, so);
        if (failed > 0)
            throw std::runtime_error("calibrate: " + std::to_string(failed) + " run(s) of " + target.label() +
                                     " failed at these values; their logs are in " + (so.out_dir / "logs").string());
        std::vector<double> seeds_values;
        for (const sweep::Point& p : sweep_plan.points) {
            const auto summary = sweep::read_json(sweep::point_dir(so.out_dir, p) / "summary.json");
            const double v = summary ? summary_number(*summary, target.path) : NAN;
            if (std::isnan(v))
                throw std::invalid_argument(plan_.file.string() + ": targets[" + std::to_string(t) + "].path = \"" +
                                            target.path + "\" is not a number in " +
                                            (sweep::point_dir(so.out_dir, p) / "summary.json").string());
            seeds_values.push_back(v);
        }
        const sweep::ColumnStats stats = sweep::column_stats(seeds_values);
        return {stats.mean, stats.sd, stats.n};
    }

    const CalibrationPlan& plan_;
    const CalibrateOptions& options_;
};

}  // namespace

double summary_number(const nlohmann::json& summary, const std::string& path) {
    const nlohmann::json* node = &summary;
    for (const PathStep& step : parse_key_path(path)) {
        if (step.is_index()) {
            if (!node->is_array() || step.index >= node->size()) return NAN;
            node = &(*node)[step.index];
        } else {
            if (!node->is_object() || !node->contains(step.key)) return NAN;
            node = &(*node)[step.key];
        }
    }
    return node->is_number() ? node->get<double>() : NAN;
}

CalibrationResult run_calibration(const CalibrationPlan& plan, const CalibrateOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const fs::path record = options.out_dir / "calibration_plan.json";
    if (fs::exists(record)) {
        const auto held = sweep::read_json(record);
        if (!held || *held != plan.identity())
            throw std::invalid_argument("--out " + options.out_dir.string() +
                                        " holds a different calibration (its calibration_plan.json): choose another "
                                        "folder, or delete it to start again");
    } else {
        if (fs::exists(options.out_dir) && !fs::is_empty(options.out_dir))
            throw std::invalid_argument("--out " + options.out_dir.string() +
                                        " is not empty and holds no calibration: choose another folder");
        fs::create_directories(options.out_dir);
        write_file_atomically(record, plan.identity().dump(2) + "\n");
    }

    Search search(plan, options);
    const std::size_t n = plan.parameters.size();
    std::vector<double> u(n), lower(n, 0.0), upper(n, 1.0);
    for (std::size_t k = 0; k < n; ++k) u[k] = to_unit(plan.parameters[k], plan.parameters[k].start);
    nlopt::opt opt(algorithm_of(plan.optimizer), static_cast<unsigned>(n));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_maxeval(plan.max_evaluations);
    opt.set_xtol_abs(plan.parameter_tolerance);
    // A first step of at most a quarter of each range (the seeds' noise is a
    // few per cent of a target: smaller steps would chase it), and no longer
    // than the way to the nearer bound, which BOBYQA would otherwise close by
    // moving the start.
    std::vector<double> steps(n);
    for (std::size_t k = 0; k < n; ++k) steps[k] = std::clamp(std::min(u[k], 1.0 - u[k]), 0.01, 0.25);
    opt.set_initial_step(steps);
    // NLopt turns an exception in the objective into a bare failure: the
    // objective keeps it, stops the search, and it is thrown again below.
    struct Context {
        Search* search;
        const CalibrationPlan* plan;
        std::exception_ptr error;
        bool within = false;
    } context{&search, &plan, nullptr, false};
    opt.set_min_objective(
        [](unsigned dims, const double* x, double*, void* data) -> double {
            auto* c = static_cast<Context*>(data);
            std::vector<double> values(dims);
            for (unsigned k = 0; k < dims; ++k) values[k] = from_unit(c->plan->parameters[k], x[k]);
            Evaluation e;
            try {
                e = c->search->evaluate(values);
            } catch (...) {
                c->error = std::current_exception();
                throw nlopt::forced_stop();
            }
            c->within = true;
            for (std::size_t t = 0; t < e.targets.size(); ++t)
                c->within = c->within &&
                            std::fabs(e.targets[t].mean - c->plan->targets[t].value) <= c->plan->targets[t].tolerance;
            if (c->within) throw nlopt::forced_stop();
            return e.objective;
        },
        &context);
    double best = 0.0;
    std::string reason;
    try {
        const nlopt::result result = opt.optimize(u, best);
        switch (result) {
            case nlopt::MAXEVAL_REACHED: reason = "max_evaluations reached"; break;
            case nlopt::XTOL_REACHED: reason = "the steps fell below parameter_tolerance"; break;
            case nlopt::FTOL_REACHED: reason = "the objective stopped improving"; break;
            case nlopt::SUCCESS: reason = "the optimizer converged (its trust region shrank to its end)"; break;
            default:
                reason = "the optimizer stopped (NLopt result " + std::to_string(static_cast<int>(result)) + ")";
                break;
        }
    } catch (const nlopt::forced_stop&) {
        if (context.error) std::rethrow_exception(context.error);
        reason = "every target within its tolerance";
    } catch (const nlopt::roundoff_limited&) {
        reason = "the optimizer was limited by rounding (the targets' noise)";
    }
    search.result.stop_reason = reason;
    search.result.wall_time_s = seconds_since(start);
    write_calibration_outputs(plan, options.out_dir, search.result);
    return search.result;
}

}  // namespace soilbin::calibrate
