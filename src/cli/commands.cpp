#include "cli/commands.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>

#include "calibrate/run_calibration.hpp"
#include "checkpoint/run_checkpoint.hpp"
#include "compare/compare_engines.hpp"
#include "compare/compare_ensembles.hpp"
#include "engines/engine.hpp"
#include "metrics/metrics_table.hpp"
#include "metrics/recompute_metrics.hpp"
#include "observers/frames_file.hpp"
#include "observers/vtk_files.hpp"
#include "packing/packing.hpp"
#include "pictures/montage.hpp"
#include "pictures/render_results.hpp"
#include "scenario/derived.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/run_simulation.hpp"
#include "sweep/mpi_sweep.hpp"
#include "sweep/run_sweep.hpp"
#include "viewer/view_page.hpp"

namespace soilbin {

namespace {

struct Arguments {
    std::string scenario;
    std::vector<std::string> overrides;
    std::vector<std::string> box2d_overrides;  // compare: applied to the box2d run only
    std::string engine = "reference";
    std::string out_dir;
    int threads = 1;
    bool quiet = false;
    bool no_pictures = false;
    std::string results_dir;
    pictures::RenderOptions render;
    std::string montage_out;
    std::vector<std::string> montage_dirs, montage_labels;
    std::string view_out;
    // sweep
    std::vector<std::string> vary;
    int seeds = 1;
    int box2d_seeds = 1;  // compare --seeds: the hybrid's own members
    int jobs = 1;
    bool yes = false, list = false, collect = false;
    std::optional<std::size_t> point;
    std::string command_line;
    std::string resume_dir;  // run --resume DIR
    bool engine_given = false;
};

// Before any work: a run would otherwise find out only after its physics.
void check_render_options(const pictures::RenderOptions& options) {
    if (options.colour_speed && options.colour_displacement)
        throw std::invalid_argument("--colour-speed and --colour-displacement both fill the discs: choose one");
}

// The pictures and plots of a results folder; prints where they went.
void render_into(const std::filesystem::path& dir, const pictures::RenderOptions& options) {
    const auto written = pictures::render_results(dir, options);
    std::printf("pictures: %zu files in %s and %s\n", written.size(), (dir / "pictures").string().c_str(),
                (dir / "plots").string().c_str());
}

// A lab test's numbers, one a line: the scalars of summary.json's "lab", and each biaxial test's.
void print_lab_numbers(const std::string& name, const nlohmann::json& lab) {
    std::printf("%s: lab test %s on %zu discs\n", name.c_str(), lab["kind"].get<std::string>().c_str(),
                lab["specimen"]["discs"].get<std::size_t>());
    const auto print_scalars = [](const nlohmann::json& table, const char* indent) {
        for (const auto& [key, value] : table.items())
            if (value.is_number()) std::printf("%s%-40s %.6g\n", indent, key.c_str(), value.get<double>());
    };
    print_scalars(lab, "  ");
    if (lab.contains("tests"))
        for (const auto& test : lab["tests"]) {
            std::printf("  test at %g Pa\n", test["confining_Pa"].get<double>());
            print_scalars(test, "    ");
        }
}

// `run --resume DIR`: the scenario and engine the checkpoint was written by,
// unless the command names them (then they must be the same).
Scenario resumed_scenario(const Arguments& a, RunOptions& options) {
    if (!a.out_dir.empty() && std::filesystem::path(a.out_dir) != std::filesystem::path(a.resume_dir))
        throw std::invalid_argument("--resume " + a.resume_dir + " writes its results there; drop --out " + a.out_dir);
    options.out_dir = a.resume_dir;
    const CheckpointHeader header = read_checkpoint_header(options.out_dir / "checkpoint.bin");
    options.engine = a.engine_given ? a.engine : header.engine;
    if (!a.scenario.empty()) {
        options.resolved_scenario_toml = resolved_scenario_text(a.scenario, a.overrides);
        return load_scenario(a.scenario, a.overrides);
    }
    if (!a.overrides.empty())
        throw std::invalid_argument(
            "--resume without a scenario runs the checkpoint's as it was: --set needs the "
            "scenario file too (and the same values)");
    options.resolved_scenario_toml = header.scenario_toml;
    // Relative paths in it (a packing file) are the run's own, from where it was started.
    return load_scenario_from_string(header.scenario_toml, "checkpoint.bin", {});
}

int command_run(const Arguments& a) {
    check_render_options(a.render);
    RunOptions options;
    options.threads = a.threads;
    options.show_progress = !a.quiet;
    options.resume = !a.resume_dir.empty();
    if (!options.resume && a.scenario.empty()) throw std::invalid_argument("run: a scenario file, or --resume DIR");
    const Scenario s = options.resume ? resumed_scenario(a, options) : load_scenario(a.scenario, a.overrides);
    if (!options.resume) {
        options.engine = a.engine;
        options.out_dir =
            a.out_dir.empty() ? std::filesystem::path("results") / s.name : std::filesystem::path(a.out_dir);
        options.resolved_scenario_toml = resolved_scenario_text(a.scenario, a.overrides);
    }
    const nlohmann::json summary = run_simulation(s, options);
    if (s.lab.kind != LabKind::none) {
        print_lab_numbers(s.name, summary["lab"]);
        std::printf("results: %s (summary.json, lab_curve.csv, plots/lab_curve.png)\n",
                    options.out_dir.string().c_str());
        return 0;
    }
    std::printf("%s: %s engine, %zu elements, %lld steps, %.3f s simulated in %.2f s wall, %.3g particle-steps/s\n",
                s.name.c_str(), options.engine.c_str(), summary["elements"].get<std::size_t>(),
                summary["steps"].get<long long>(), summary["simulated_time_s"].get<double>(),
                summary["wall_time_s"].get<double>(), summary["particle_steps_per_second"].get<double>());
    const auto& broken = summary["bonds_broken"];
    std::printf("bonds: %zu installed, %zu intact; broken tensile %zu, shear-compression %zu, shear-tension %zu\n",
                summary["bonds_initial"].get<std::size_t>(), summary["bonds_intact"].get<std::size_t>(),
                broken["tensile"].get<std::size_t>(), broken["shear_compression"].get<std::size_t>(),
                broken["shear_tension"].get<std::size_t>());
    std::printf("results: %s\n", options.out_dir.string().c_str());
    if (!a.no_pictures) render_into(options.out_dir, a.render);
    if (s.run.frames_every_s > 0.0)
        std::printf("frames: %zu in %s; `soilbin view %s` writes a page that plays them\n",
                    frame_count(s.run.duration_s, s.run.frames_every_s),
                    (options.out_dir / "frames.bin").string().c_str(), options.out_dir.string().c_str());
    return 0;
}

int command_montage(const Arguments& a) {
    check_render_options(a.render);
    if (!a.montage_labels.empty() && a.montage_labels.size() != a.montage_dirs.size())
        throw std::invalid_argument("montage: " + std::to_string(a.montage_labels.size()) + " labels for " +
                                    std::to_string(a.montage_dirs.size()) + " results folders");
    std::vector<pictures::MontagePanel> panels;
    for (std::size_t k = 0; k < a.montage_dirs.size(); ++k) {
        if (!std::filesystem::is_directory(a.montage_dirs[k]))
            throw std::invalid_argument(a.montage_dirs[k] + ": no such results folder");
        panels.push_back({a.montage_dirs[k], a.montage_labels.empty() ? std::string() : a.montage_labels[k]});
    }
    std::filesystem::path stem = a.montage_out;
    if (stem.extension() == ".png" || stem.extension() == ".svg" || stem.extension() == ".pdf")
        stem.replace_extension();
    if (stem.has_parent_path()) std::filesystem::create_directories(stem.parent_path());
    std::vector<pictures::ImageFormat> formats{pictures::ImageFormat::png};
    if (a.render.svg) formats.push_back(pictures::ImageFormat::svg);
    if (a.render.pdf) formats.push_back(pictures::ImageFormat::pdf);
    for (const pictures::ImageFormat format : formats)
        std::printf("montage: %s\n", pictures::write_montage(stem, format, panels, a.render).string().c_str());
    return 0;
}

int command_render(const Arguments& a) {
    check_render_options(a.render);
    if (!std::filesystem::is_directory(a.results_dir))
        throw std::invalid_argument(a.results_dir + ": no such results folder");
    render_into(a.results_dir, a.render);
    return 0;
}

int command_metrics(const Arguments& a) {
    const metrics::RecomputedMetrics recomputed = metrics::recompute_metrics(a.results_dir);
    std::fputs(metrics::metrics_table(recomputed.metrics).c_str(), stdout);
    std::fputs(metrics::fabric_table(recomputed.fabric).c_str(), stdout);
    std::printf("metrics: %s\n", (std::filesystem::path(a.results_dir) / "summary.json").string().c_str());
    return 0;
}

int command_vtk(const Arguments& a) {
    const std::size_t frames = frames_to_vtk(a.results_dir);
    std::printf("vtk: %zu frames in %s (open discs.pvd, bonds.pvd and tools.pvd in ParaView)\n", frames,
                (std::filesystem::path(a.results_dir) / "vtk").string().c_str());
    return 0;
}

int command_view(const Arguments& a) {
    const auto written = viewer::write_view_page(a.results_dir, a.view_out);
    std::printf("view: %s (open it in a browser; it needs no server)\n", written.string().c_str());
    return 0;
}

int command_compare(const Arguments& a, bool ensemble_wanted) {
    const Scenario reference = load_scenario(a.scenario, a.overrides);
    std::vector<std::string> box2d_overrides = a.overrides;
    box2d_overrides.insert(box2d_overrides.end(), a.box2d_overrides.begin(), a.box2d_overrides.end());
    const Scenario box2d = load_scenario(a.scenario, box2d_overrides);
    if (reference.run.checkpoint_every_s > 0.0 || box2d.run.checkpoint_every_s > 0.0)
        throw std::invalid_argument(
            "compare writes no checkpoints (the box2d engine cannot): set "
            "run.checkpoint_every_s = 0 (--set run.checkpoint_every_s=0)");
    CompareOptions options;
    options.out_dir = a.out_dir.empty() ? std::filesystem::path("results") / (reference.name + "-compare")
                                        : std::filesystem::path(a.out_dir);
    options.threads = a.threads;
    options.show_progress = !a.quiet;
    options.reference_scenario_toml = resolved_scenario_text(a.scenario, a.overrides);
    options.box2d_scenario_toml = resolved_scenario_text(a.scenario, box2d_overrides);
    options.pictures = !a.no_pictures;
    if (ensemble_wanted) {
        EnsembleOptions ensemble;
        ensemble.reference_members = a.seeds;
        ensemble.box2d_members = a.box2d_seeds;
        const CompareResult result = compare_ensembles(reference, box2d, options, ensemble);
        for (const auto& m : result.report["statistics"])
            std::printf("%-44s reference %-12.6g +/- %-10.3g box2d %-12.6g tolerance %-10.3g %s\n",
                        m["name"].get<std::string>().c_str(), m["reference"]["mean"].get<double>(),
                        m["reference"]["sd"].get<double>(), m["box2d"]["mean"].get<double>(),
                        m["tolerance"].get<double>(), m["verdict"].get<std::string>().c_str());
        std::printf("%s: %s (reference members %d, horizon %s s); report in %s\n", reference.name.c_str(),
                    result.pass ? "PASS" : "FAIL", a.seeds, result.report["horizon_s"].dump().c_str(),
                    (options.out_dir / "compare.md").string().c_str());
        return result.pass ? 0 : 1;
    }
    const CompareResult result = compare_engines(reference, box2d, options);
    for (const auto& m : result.report["metrics"])
        std::printf("%-40s reference %-12.6g box2d %-12.6g tolerance %-10.3g %s\n",
                    m["name"].get<std::string>().c_str(), m["reference"].get<double>(), m["box2d"].get<double>(),
                    m["tolerance"].get<double>(), m["pass"].get<bool>() ? "pass" : "FAIL");
    std::printf("%s: %s; report in %s\n", reference.name.c_str(), result.pass ? "PASS" : "FAIL",
                (options.out_dir / "compare.md").string().c_str());
    return result.pass ? 0 : 1;
}

int command_info(const Arguments& a) {
    const Scenario s = load_scenario(a.scenario, a.overrides);
    const Dashpots eta = dashpots(s);
    const TimeStepBounds dt = time_step_bounds(s);
    const Discs discs = initial_packing(s);
    std::printf("scenario          %s (%s)\n", s.name.c_str(), s.source_file.string().c_str());
    std::printf("bin               %.3f m wide x %.3f m deep\n", s.bin.width_m, s.bin.depth_m);
    std::printf("elements          %zu %s\n", discs.size(),
                s.packing.kind == PackingKind::file
                    ? "from the packing file"
                    : "before settling (settling trims the bed above y = 0, and the tools are cut in)");
    for (std::size_t t = 0; t < s.packing.diameters_m.size(); ++t) {
        const double r = 0.5 * s.packing.diameters_m[t], m = s.packing.masses_kg[t];
        std::printf(
            "element type %zu    d = %.4f m, m = %.4f kg, I = m r^2/2 = %.3e kg m^2%s\n", t, 2 * r, m, 0.5 * m * r * r,
            s.packing.kind == PackingKind::file ? ""
                                                : (", fraction " + std::to_string(s.packing.fractions[t])).c_str());
    }
    std::printf("springs           k_np = %.4g, k_t = %.4g, k_sp = %.4g N/m\n", s.contact.kn_N_per_m,
                s.contact.kt_N_per_m, s.contact.ks_N_per_m);
    std::printf("dashpots          eta_n = %.4g, eta_t = %.4g, eta_s = %.4g N s/m (sqrt(2 m_2 k) unless set)\n",
                eta.eta_n_Ns_per_m, eta.eta_t_Ns_per_m, eta.eta_s_Ns_per_m);
    std::printf(
        "cohesion force    C = %.4g N; friction phi = %.2f deg; d_c = %.4g (tensile limit %.3g m for two "
        "%.4f m discs)\n",
        s.contact.cohesion_N, s.contact.friction_deg, s.contact.dc, s.contact.dc * s.packing.diameters_m.back(),
        0.5 * s.packing.diameters_m.back());
    std::printf("damping scheme    %s\n",
                s.contact.damping == DampingScheme::implicit_per_disc ? "implicit per disc" : "explicit (paper)");
    std::printf("normal joints     %s\n", s.contact.joints == bonds::NormalJoints::fig5
                                              ? "Fig. 5 (eq. 2 never pulls, eq. 3 never pushes)"
                                              : "linear (eqs. 2 and 3 as written)");
    std::printf(
        "time step         dt = %.3g s; eq. 11 bound %.3g s; spring bound %.3g s; explicit-dashpot bound "
        "%.3g s%s\n",
        s.run.dt_s, dt.eq11_s, dt.spring_s, dt.explicit_damping_s,
        s.contact.damping == DampingScheme::implicit_per_disc ? " (lifted by the implicit scheme)" : "");
    std::printf("governing bound   %.3g s (%s)\n", dt.governing_s, dt.governing_name);
    std::printf("steps             %lld for %.3f s (settling not included)\n", static_cast<long long>(run_steps(s)),
                s.run.duration_s);
    if (s.run.frames_every_s > 0.0)
        std::printf("frames            %zu, every %.4g s, for soilbin view\n",
                    frame_count(s.run.duration_s, s.run.frames_every_s), s.run.frames_every_s);
    else
        std::printf("frames            none (set run.frames_every_s for soilbin view)\n");
    for (const ToolSettings& tool : s.tools)
        std::printf("tool              %s: %zu convex pieces, friction %.1f deg\n", tool.name.c_str(),
                    tool.pieces.size(), tool.friction_deg);
    return 0;
}

int command_sweep(const Arguments& a, bool seeds_given) {
    sweep::PlanRequest request;
    request.scenario = a.scenario;
    request.vary = a.vary;
    request.seeds = a.seeds;
    request.seeds_given = seeds_given;
    request.sets = a.overrides;
    request.allow_large = a.yes;
    request.only_point = a.point;
    if (a.list || a.collect) request.only_point = std::size_t{0};  // nothing runs: the points need no check
    const sweep::Plan plan = sweep::make_plan(request);
    if (a.list) {
        for (const sweep::Point& p : plan.points) {
            std::printf("%zu %s", p.index, p.id.c_str());
            for (const std::string& o : plan.overrides(p)) std::printf(" --set %s", o.c_str());
            std::printf("\n");
        }
        return 0;
    }
    const Scenario base = load_scenario(a.scenario, a.overrides);
    sweep::SweepOptions options;
    options.out_dir = a.out_dir.empty() ? std::filesystem::path("results") / (base.name + "-sweep")
                                        : std::filesystem::path(a.out_dir);
    options.engine = a.engine;
    options.jobs = a.jobs;
    options.threads = a.threads;
    options.quiet = a.quiet;
    options.pictures = !a.no_pictures;
    options.command_line = a.command_line;
    make_engine(a.engine, base, World{});  // an unknown engine is refused before anything is written
    if (sweep::launched_by_mpirun() && !a.point && !a.collect) {
#ifdef SOILBIN_HAVE_MPI
        bool rank_0 = false;
        const std::size_t failed = sweep::run_sweep_mpi(plan, options, rank_0);
        if (rank_0)
            std::printf("sweep: %zu points, %zu failed; tables in %s\n", plan.points.size(), failed,
                        options.out_dir.string().c_str());
        return failed == 0 ? 0 : 1;
#else
        throw std::invalid_argument(
            "this soilbin was built without MPI (Debian's libopenmpi-dev): run the sweep with --jobs, or each --point "
            "under a scheduler and then --collect");
#endif
    }
    sweep::claim_out_dir(plan, options, a.collect);
    if (a.point) {
        sweep::run_point(plan, *a.point, options);
        return 0;
    }
    if (a.collect) {
        const sweep::SweepTables tables = sweep::collect_sweep(plan, options);
        std::printf("sweep: %zu of %zu points done; tables in %s\n", tables.points_done, plan.points.size(),
                    options.out_dir.string().c_str());
        return 0;
    }
    options.point_command = {"soilbin", "sweep", a.scenario, "--out", options.out_dir.string(), "--engine", a.engine};
    for (const std::string& v : a.vary) options.point_command.insert(options.point_command.end(), {"--vary", v});
    for (const std::string& o : a.overrides) options.point_command.insert(options.point_command.end(), {"--set", o});
    if (seeds_given) options.point_command.insert(options.point_command.end(), {"--seeds", std::to_string(a.seeds)});
    if (a.yes) options.point_command.push_back("--yes");
    const std::size_t failed = sweep::run_sweep(plan, options);
    std::printf(
        "sweep: %zu points, %zu failed; tables in %s (sweep.csv, sweep_summary.csv, sweep.json, plots/, "
        "montage.png)\n",
        plan.points.size(), failed, options.out_dir.string().c_str());
    return failed == 0 ? 0 : 1;
}

int command_calibrate(const Arguments& a) {
    const calibrate::CalibrationPlan plan = calibrate::load_calibration(a.scenario);
    calibrate::CalibrateOptions options;
    options.out_dir = a.out_dir.empty() ? std::filesystem::path("results") / (plan.name + "-calibration")
                                        : std::filesystem::path(a.out_dir);
    options.engine = a.engine;
    options.jobs = a.jobs;
    options.threads = a.threads;
    options.quiet = a.quiet;
    make_engine(a.engine, load_scenario(plan.targets.front().scenario), World{});  // an unknown engine, before any run
    const calibrate::CalibrationResult result = calibrate::run_calibration(plan, options);
    const calibrate::Evaluation& best = result.evaluations[result.best];
    std::printf("calibrate: %zu evaluations, %s; best is evaluation %zu, objective %.4g\n", result.evaluations.size(),
                result.stop_reason.c_str(), result.best, best.objective);
    for (std::size_t k = 0; k < plan.parameters.size(); ++k)
        std::printf("  %-32s %.6g\n", plan.parameters[k].key.c_str(), best.parameters[k]);
    for (std::size_t t = 0; t < plan.targets.size(); ++t)
        std::printf("  %-48s %.6g (wanted %.6g +/- %.3g)\n", plan.targets[t].label().c_str(), best.targets[t].mean,
                    plan.targets[t].value, plan.targets[t].tolerance);
    std::printf("results: %s (report.md, calibration.csv, best.toml, plots/convergence.png)\n",
                options.out_dir.string().c_str());
    return 0;
}

// --threads and --jobs: a positive integer, said plainly (CLI11's own
// range check prints the largest double in 300 digits).
const CLI::Validator kPositiveInteger(
    [](std::string& text) -> std::string {
        std::size_t used = 0;
        long value = 0;
        try {
            value = std::stol(text, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != text.size() || text.empty() || value < 1 || value > 4096)
            return "must be a positive integer (1 to 4096), not '" + text + "'";
        return "";
    },
    "POSITIVE INTEGER");

// The results folder is checked before minutes of settling: a file there
// would only be found when the results are written.
void check_out_dir(const std::string& out_dir) {
    std::error_code ec;
    if (!out_dir.empty() && std::filesystem::exists(out_dir, ec) && !std::filesystem::is_directory(out_dir, ec))
        throw std::invalid_argument("--out " + out_dir + " is a file, not a folder: choose a folder for the results");
}

// What `run` and `compare` both take.
void add_run_options(CLI::App* command, Arguments& a, const std::string& default_out, bool scenario_required = true) {
    command->add_option("scenario", a.scenario, "scenario file (TOML)")->required(scenario_required);
    command->add_option("--out", a.out_dir, "results folder (default " + default_out + ")");
    command->add_option("--set", a.overrides, "override a key: --set run.duration_s=0.1");
    command->add_option("--threads", a.threads, "worker threads")->check(kPositiveInteger);
    command->add_flag("--quiet", a.quiet, "no progress on stderr");
}

}  // namespace

// Bad input (exit 2). Every rank of an mpirun reads the same input and finds
// the same problems: rank 0 alone says them, and the others wait a moment
// before they exit, as mpirun stops the whole job at the first rank that fails.
static int refuse_input(const std::string& message) {
    if (!sweep::is_mpi_worker_rank()) {
        std::cerr << "soilbin: " << message << "\n";
    } else {
        std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    return 2;
}

int soilbin_main(int argc, char** argv) {
    CLI::App app{"soilbin: 2D bonded-disc DEM of a vibrating subsoiler cracking cohesive soil"};
    app.require_subcommand(1);
    Arguments a;
    CLI::App* run = app.add_subcommand("run", "run a scenario and write its results");
    add_run_options(run, a, "results/<scenario name>", false);
    run->add_option("--resume", a.resume_dir,
                    "go on from DIR/checkpoint.bin (run.checkpoint_every_s) to the results an uninterrupted run "
                    "writes; the scenario is the checkpoint's unless given");
    CLI::Option* engine_option = run->add_option(
        "--engine", a.engine,
        "reference (the fast double-precision DEM kernel), plain (the same model written plainly: slower, "
        "the same bits on one thread) or box2d (the Box2D hybrid)");
    CLI::App* compare =
        app.add_subcommand("compare", "run a scenario on both engines and compare (exit 1 if they differ)");
    add_run_options(compare, a, "results/<scenario name>-compare");
    compare->add_option("--set-box2d", a.box2d_overrides, "override a key for the box2d run only");
    compare->add_flag("--no-pictures", a.no_pictures, "skip the two runs' pictures");
    CLI::Option* compare_seeds = compare->add_option(
        "--seeds", a.seeds,
        "judge by the reference's own spread: N >= 2 reference runs from perturbed starts of the bed "
        "(docs/box2d-engine.md)");
    compare_seeds->check(kPositiveInteger);
    compare->add_option("--box2d-seeds", a.box2d_seeds, "with --seeds: M hybrid runs from perturbed starts (default 1)")
        ->check(kPositiveInteger)
        ->needs(compare_seeds);
    run->add_flag("--no-pictures", a.no_pictures, "skip the pictures and plots at the end");
    CLI::App* render = app.add_subcommand("render", "redraw the pictures and plots of a results folder");
    render->add_option("results", a.results_dir, "results folder of a run")->required();
    CLI::App* montage = app.add_subcommand("montage", "the final pictures of several runs, labelled, in one picture");
    montage->add_option("out", a.montage_out, "picture to write (.png; also .svg/.pdf with --svg/--pdf)")->required();
    montage->add_option("results", a.montage_dirs, "results folders, in order")->required();
    montage->add_option("--label", a.montage_labels, "one label per folder, in order (default: the folder names)");
    for (CLI::App* sub : {run, render, montage}) {
        sub->add_flag("--svg", a.render.svg, "also write the pictures and plots as SVG");
        sub->add_flag("--pdf", a.render.pdf, "also write the pictures and plots as PDF");
        sub->add_flag("--colour-modes", a.render.colour_modes, "draw broken bonds coloured by failure mode");
        sub->add_flag("--colour-displacement", a.render.colour_displacement,
                      "fill the discs coloured by their displacement since t = 0");
        sub->add_flag("--colour-speed", a.render.colour_speed, "fill the discs coloured by their speed (m/s)");
        sub->add_flag("--failure-zones", a.render.failure_zones,
                      "outline each tool's failure zone and its failure plane in the final picture");
    }
    CLI::App* metrics =
        app.add_subcommand("metrics", "recompute the failure metrics of a results folder into its summary.json");
    metrics->add_option("results", a.results_dir, "results folder of a run")->required();
    CLI::App* view = app.add_subcommand("view", "write one HTML page that plays a run's frames (run.frames_every_s)");
    view->add_option("results", a.results_dir, "results folder of a run with frames")->required();
    view->add_option("--out", a.view_out, "page to write (default RESULTS/view.html)");
    CLI::App* vtk = app.add_subcommand(
        "vtk", "write a finished run's viewer frames as VTK files for ParaView (discs, bonds, tools)");
    vtk->add_option("results", a.results_dir, "results folder of a run with frames")->required();
    CLI::App* sweep =
        app.add_subcommand("sweep", "run a scenario over a grid of values and seeds; tables with the spread");
    add_run_options(sweep, a, "results/<scenario name>-sweep");
    sweep->add_option("--vary", a.vary, "a key and its values: --vary contact.dc=0.001,0.005,0.05 (repeatable)");
    CLI::Option* seeds = sweep->add_option("--seeds", a.seeds, "seeds per grid point: run.seed = 1..N (default 1)");
    sweep->add_option("--jobs", a.jobs, "points run at once, each with --threads")->check(kPositiveInteger);
    sweep->add_option("--engine", a.engine, "reference, plain or box2d");
    sweep->add_flag("--yes", a.yes, "run a grid of over 10,000 points");
    sweep->add_flag("--no-pictures", a.no_pictures, "write the tables only: no plots/, no montage.png");
    sweep->add_flag("--list", a.list, "print the points, one a line (index, id, overrides), and run nothing");
    sweep->add_option("--point", a.point, "run only the point of this index (for a job array)");
    sweep->add_flag("--collect", a.collect, "write the tables from the points done so far, and run nothing");
    CLI::App* calibrate = app.add_subcommand(
        "calibrate", "fit scenario keys to target numbers of lab tests or bin runs (NLopt, ensemble means over seeds)");
    calibrate->add_option("calibration", a.scenario, "calibration file (TOML; docs/calibration.md)")->required();
    calibrate->add_option("--out", a.out_dir, "results folder (default results/<name>-calibration)");
    calibrate->add_option("--jobs", a.jobs, "runs at once, each with --threads")->check(kPositiveInteger);
    calibrate->add_option("--threads", a.threads, "worker threads per run")->check(kPositiveInteger);
    calibrate->add_option("--engine", a.engine, "reference, plain or box2d");
    calibrate->add_flag("--quiet", a.quiet, "no progress on stderr");
    CLI::App* info = app.add_subcommand("info", "validate a scenario and print its derived quantities");
    info->add_option("scenario", a.scenario, "scenario file (TOML)")->required();
    info->add_option("--set", a.overrides, "override a key: --set run.dt_s=2e-5");
    for (int k = 0; k < argc; ++k) a.command_line += (k ? " " : "") + std::string(k ? argv[k] : "soilbin");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    try {
        check_out_dir(a.out_dir);
        a.engine_given = engine_option->count() > 0;
        if (run->parsed()) return command_run(a);
        if (compare->parsed()) return command_compare(a, compare_seeds->count() > 0);
        if (render->parsed()) return command_render(a);
        if (montage->parsed()) return command_montage(a);
        if (metrics->parsed()) return command_metrics(a);
        if (view->parsed()) return command_view(a);
        if (vtk->parsed()) return command_vtk(a);
        if (sweep->parsed()) return command_sweep(a, seeds->count() > 0);
        if (calibrate->parsed()) return command_calibrate(a);
        return command_info(a);
    } catch (const ScenarioError& e) {  // bad input: every rank of an mpirun finds it, rank 0 says it
        return refuse_input("invalid scenario:\n" + std::string(e.what()));
    } catch (const std::invalid_argument& e) {
        return refuse_input(e.what());
    } catch (const std::exception& e) {  // may be one rank's alone: every rank says it
        std::cerr << "soilbin: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace soilbin
