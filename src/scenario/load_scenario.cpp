#include "scenario/load_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "geometry/arc_pieces.hpp"
#include "scenario/derived.hpp"
#include "scenario/overrides.hpp"
#include "scenario/toml_reader.hpp"

namespace soilbin {

namespace {

namespace fs = std::filesystem;
using P = Presence;

// ---------------------------------------------------------------- formatting

std::string printf_double(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

// Millimetre resolution, and no "-0.000" for a coordinate that is zero up to rounding.
std::string mm_text(double v_m) {
    const double rounded_m = std::round(v_m * 1000.0) / 1000.0;
    return printf_double("%.3f", rounded_m == 0.0 ? 0.0 : rounded_m);
}

std::string point_text(Vec2 p) {
    std::string out = "(";  // appended piecewise: GCC 12 warns (falsely, -Wrestrict) on "(" + std::string
    out += mm_text(p.x);
    out += ", ";
    out += mm_text(p.y);
    out += ')';
    return out;
}

std::string join_lines(const std::vector<std::string>& lines) {
    std::string out;
    for (const auto& line : lines) out += (out.empty() ? "" : "\n") + line;
    return out;
}

// ---------------------------------------------------------------- range rules

struct Rule {
    const char* text;       // completes "KEY = VALUE ..."
    bool (*holds)(double);  // false for NaN too: each rule is written as a positive test
};

const Rule kPositive{"must be > 0", [](double v) { return v > 0.0; }};
const Rule kNonNegative{"must be >= 0", [](double v) { return v >= 0.0; }};
const Rule kAngle{"must be in [0, 90) degrees", [](double v) { return v >= 0.0 && v < 90.0; }};
const Rule kOpenUnit{"must be strictly inside (0, 1)", [](double v) { return v > 0.0 && v < 1.0; }};
const Rule kUnitInterval{"must be in [0, 1]", [](double v) { return v >= 0.0 && v <= 1.0; }};
const Rule kAny{"", [](double) { return true; }};

// A number that obeys `rule`; nullopt when absent, mistyped or out of range
// (the last two with an error).
std::optional<double> checked(TomlReader& r, const std::string& path, std::string_view hint, const Rule& rule,
                              Presence presence) {
    const auto v = r.number(path, hint, presence);
    if (v && !rule.holds(*v)) {
        r.error_at(path, path + " = " + number_text(*v) + " " + rule.text);
        return std::nullopt;
    }
    return v;
}

// A required number; 0 when it is missing or wrong (and an error is recorded).
double required(TomlReader& r, const std::string& path, std::string_view hint, const Rule& rule) {
    return checked(r, path, hint, rule, P::required).value_or(0.0);
}

double optional_or(TomlReader& r, const std::string& path, std::string_view hint, const Rule& rule, double fallback) {
    return checked(r, path, hint, rule, P::optional).value_or(fallback);
}

// Each element must obey `rule`; an empty array is an error too.
std::vector<double> required_array(TomlReader& r, const std::string& path, std::string_view hint, const Rule& rule) {
    auto values = r.number_array(path, hint, P::required);
    if (!values) return {};
    if (values->empty()) r.error_at(path, path + " is empty; it needs one entry per element type");
    for (std::size_t i = 0; i < values->size(); ++i) {
        const std::string element = path + "[" + std::to_string(i) + "]";
        if (!rule.holds((*values)[i]))
            r.error_at(element, element + " = " + number_text((*values)[i]) + " " + rule.text);
    }
    return *values;
}

// The value of a "kind" key, its default when absent, or nullopt when it is
// wrong (already reported) and the keys that depend on it cannot be read.
std::optional<std::string> read_kind(TomlReader& r, const std::string& path, std::string_view hint,
                                     const std::vector<std::string>& choices,
                                     std::optional<std::string> fallback = std::nullopt) {
    const bool present = r.has(path);
    auto kind = r.choice(path, hint, choices, fallback ? P::optional : P::required);
    if (kind || present) return kind;
    return fallback;
}

// Keys of another kind are ignored rather than refused, so that one --set
// (tools[0].motion.kind=static, packing.kind=file) can switch kinds.
void ignore_keys(TomlReader& r, const std::string& table_path, std::initializer_list<const char*> keys) {
    for (const char* key : keys) r.mark_read(table_path + "." + key);
}

// ---------------------------------------------------------------- sections

bool is_valid_name(const std::string& name) {
    if (name.empty() || name == "." || name == "..") return false;
    return std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
               c == '.';
    });
}

std::string read_name(TomlReader& r) {
    auto name = r.string("name", "the scenario's name; results go to results/<name>/");
    if (!name) return {};
    if (!is_valid_name(*name))
        r.error_at("name", "name = \"" + *name +
                               "\" must be a non-empty folder name of letters, digits, '.', '_' and '-' "
                               "(results go to results/<name>/)");
    return *name;
}

// A lab test's length follows from its loading (lab.*), so its file has no run.duration_s.
RunSettings read_run(TomlReader& r, bool lab_test) {
    RunSettings run;
    r.table("run", "duration and time step of the run", P::required);
    if (!lab_test)
        run.duration_s = required(r, "run.duration_s", "s, simulated time after settling, > 0", kPositive);
    else if (r.has("run.duration_s"))
        r.error_at("run.duration_s",
                   "run.duration_s: a lab test runs until its loading ends (lab.max_strain or lab.max_deflection_m); "
                   "remove the key");
    run.dt_s = required(r, "run.dt_s", "s, time step, > 0 and within the stable bound", kPositive);
    if (const auto seed = r.integer("run.seed", "integer >= 0 that drives every random choice", P::optional)) {
        if (*seed < 0)
            r.error_at("run.seed", "run.seed = " + std::to_string(*seed) + " must be >= 0");
        else
            run.seed = static_cast<std::uint64_t>(*seed);
    }
    run.gravity_m_per_s2 =
        optional_or(r, "run.gravity_m_per_s2", "m/s^2, acts in -y, >= 0", kNonNegative, run.gravity_m_per_s2);
    run.output_every_s =
        optional_or(r, "run.output_every_s", "s, timeseries sampling interval, > 0", kPositive, run.output_every_s);
    run.global_damping_per_s = optional_or(r, "run.global_damping_per_s", "1/s, viscous damping of the run, >= 0",
                                           kNonNegative, run.global_damping_per_s);
    run.frames_every_s = optional_or(r, "run.frames_every_s", "s, interval of the viewer's frames, 0: none",
                                     kNonNegative, run.frames_every_s);
    run.vtk_every_s = optional_or(r, "run.vtk_every_s", "s, interval of the VTK frames for ParaView, 0: none",
                                  kNonNegative, run.vtk_every_s);
    if (run.vtk_every_s > 0.0 && run.dt_s > 0.0 && run.vtk_every_s < run.dt_s)
        r.error_at("run.vtk_every_s", "run.vtk_every_s = " + number_text(run.vtk_every_s) +
                                          " must be 0 (no VTK frames) or at least run.dt_s = " + number_text(run.dt_s));
    run.checkpoint_every_s =
        optional_or(r, "run.checkpoint_every_s", "s, interval of checkpoint.bin for --resume, 0: none", kNonNegative,
                    run.checkpoint_every_s);
    if (run.checkpoint_every_s > 0.0 && run.dt_s > 0.0 && run.checkpoint_every_s < run.dt_s)
        r.error_at("run.checkpoint_every_s",
                   "run.checkpoint_every_s = " + number_text(run.checkpoint_every_s) +
                       " must be 0 (no checkpoints) or at least run.dt_s = " + number_text(run.dt_s));
    // A frame is taken at a step, so frames closer than a step would repeat one.
    if (run.frames_every_s > 0.0 && run.dt_s > 0.0 && run.frames_every_s < run.dt_s)
        r.error_at("run.frames_every_s", "run.frames_every_s = " + number_text(run.frames_every_s) +
                                             " must be 0 (no frames) or at least run.dt_s = " + number_text(run.dt_s));
    return run;
}

// Snapshot files are named by the millisecond, so two snapshots must be at
// least that far apart.
constexpr double kSnapshotSpacing_s = 1e-3;

// run.snapshots_s, read after the tools because its default depends on them.
std::vector<double> read_snapshots(TomlReader& r, const RunSettings& run, const std::vector<ToolSettings>& tools) {
    const std::string key = "run.snapshots_s";
    if (!r.has(key)) {
        // The start; the quarter points of each tool's motion, so that the
        // pictures show the cracks open (the paper's Fig. 14); the end.
        std::vector<double> during_s;
        for (const ToolSettings& tool : tools)
            if (tool.motion.kind != MotionKind::fixed)
                for (const double quarter : {0.25, 0.5, 0.75, 1.0})
                    during_s.push_back(tool.motion.start_s + quarter * tool.motion.duration_s);
        std::sort(during_s.begin(), during_s.end());
        std::vector<double> times{0.0};
        for (const double t : during_s)
            if (t - times.back() >= kSnapshotSpacing_s && run.duration_s - t >= kSnapshotSpacing_s) times.push_back(t);
        if (run.duration_s - times.back() >= kSnapshotSpacing_s) times.push_back(run.duration_s);
        return times;
    }
    const auto given =
        r.number_array(key, "s, increasing times in [0, run.duration_s] to save for the pictures", P::optional);
    if (!given) return {};
    for (std::size_t i = 0; i < given->size(); ++i) {
        const std::string element = key + "[" + std::to_string(i) + "]";
        const double t = (*given)[i];
        if (!(t >= 0.0 && t <= run.duration_s))
            r.error_at(element, element + " = " + number_text(t) +
                                    " must be in [0, run.duration_s = " + number_text(run.duration_s) + "]");
        else if (i > 0 && !(t - (*given)[i - 1] >= kSnapshotSpacing_s - 1e-12))
            r.error_at(element, element + " = " + number_text(t) + " must be at least 1 ms after " + key + "[" +
                                    std::to_string(i - 1) + "] = " + number_text((*given)[i - 1]) +
                                    " (increasing; snapshot files are named by the millisecond)");
    }
    return *given;
}

ContactSettings read_contact(TomlReader& r) {
    ContactSettings c;
    r.table("contact", "the contact and bond law of Table 2", P::required);
    c.kn_N_per_m = required(r, "contact.kn_N_per_m", "N/m, normal spring in compression k_np (eq. 2), > 0", kPositive);
    c.kt_N_per_m = required(r, "contact.kt_N_per_m", "N/m, normal spring in tension k_t (eq. 3), > 0", kPositive);
    c.ks_N_per_m = required(r, "contact.ks_N_per_m", "N/m, tangential spring k_sp (eq. 4), > 0", kPositive);
    c.friction_deg = required(r, "contact.friction_deg", "degrees, internal friction angle phi, in [0, 90)", kAngle);
    c.cohesion_N = required(r, "contact.cohesion_N", "N, cohesive force C (eqs. 5, 6), >= 0", kNonNegative);
    c.dc = required(r, "contact.dc", "coefficient for tensile failure, in (0, 1)", kOpenUnit);
    // Absent dashpots stay negative: derived as sqrt(2 m_2 k) (section 2.5).
    const char* eta_hint = "N s/m, dashpot, >= 0 (absent: sqrt(2 m_2 k))";
    c.eta_n_Ns_per_m = optional_or(r, "contact.eta_n_Ns_per_m", eta_hint, kNonNegative, -1.0);
    c.eta_t_Ns_per_m = optional_or(r, "contact.eta_t_Ns_per_m", eta_hint, kNonNegative, -1.0);
    c.eta_s_Ns_per_m = optional_or(r, "contact.eta_s_Ns_per_m", eta_hint, kNonNegative, -1.0);
    const auto damping =
        read_kind(r, "contact.damping", "dashpot scheme", {"implicit", "explicit"}, std::string("implicit"));
    c.damping = damping == "explicit" ? DampingScheme::explicit_paper : DampingScheme::implicit_per_disc;
    const auto joints = read_kind(r, "contact.joints", "the normal joints of Fig. 5, or eqs. 2 and 3 as written",
                                  {"fig5", "linear"}, std::string("fig5"));
    c.joints = joints == "linear" ? bonds::NormalJoints::linear : bonds::NormalJoints::fig5;
    return c;
}

Box2dSettings read_box2d(TomlReader& r) {
    Box2dSettings b;
    r.table("box2d", "settings of the Box2D hybrid engine", P::optional);
    b.units_per_m = optional_or(r, "box2d.units_per_m", "Box2D length units per metre, > 0 (1000: millimetres)",
                                kPositive, b.units_per_m);
    return b;
}

CompareTolerances read_compare(TomlReader& r) {
    CompareTolerances c;
    r.table("compare", "tolerances of soilbin compare", P::optional);
    auto read = [&r](const char* key, const char* hint, double fallback) {
        return optional_or(r, key, hint, kNonNegative, fallback);
    };
    c.bonds_broken_rel =
        read("compare.bonds_broken_rel", "relative tolerance of each failure mode's count, >= 0", c.bonds_broken_rel);
    c.bonds_broken_abs =
        read("compare.bonds_broken_abs", "bonds, absolute tolerance of each mode's count, >= 0", c.bonds_broken_abs);
    c.first_failure_s =
        read("compare.first_failure_s", "s, tolerance of the first failure's time, >= 0", c.first_failure_s);
    c.peak_force_rel =
        read("compare.peak_force_rel", "relative tolerance of each tool's peak force, >= 0", c.peak_force_rel);
    c.work_rel = read("compare.work_rel", "relative tolerance of each tool's work, >= 0", c.work_rel);
    c.kinetic_energy_rel =
        read("compare.kinetic_energy_rel",
             "RMS difference of the kinetic energy histories over the reference's RMS, >= 0", c.kinetic_energy_rel);
    c.positions_rms_m =
        read("compare.positions_rms_m", "m, RMS distance of the final positions, >= 0", c.positions_rms_m);
    c.broken_map_overlap =
        read("compare.broken_map_overlap", "least overlap of the broken-bond maps, in [0, 1]", c.broken_map_overlap);
    c.map_cell_m =
        optional_or(r, "compare.map_cell_m", "m, cell size of the broken-bond maps, > 0", kPositive, c.map_cell_m);
    return c;
}

// ---------------------------------------------------------------- lab tests

// [lab]: the kind's own keys (LabSettings); the other kinds' keys are ignored,
// so that --set lab.kind=... switches kinds.
LabSettings read_lab(TomlReader& r) {
    LabSettings lab;
    const auto kind =
        read_kind(r, "lab.kind", "\"bending\", \"biaxial\" or \"tension\"", {"bending", "biaxial", "tension"});
    lab.specimen_width_m =
        required(r, "lab.specimen_width_m", "m, the mould's width: the specimen's before loading, > 0", kPositive);
    lab.specimen_height_m =
        required(r, "lab.specimen_height_m", "m, the mould's height: the specimen's before loading, > 0", kPositive);
    lab.element_thickness_m =
        optional_or(r, "lab.element_thickness_m", "m, the discs' length a out of the plane (section 2.5), > 0",
                    kPositive, lab.element_thickness_m);
    const std::initializer_list<const char*> bending_keys{"span_m", "loading_velocity_m_per_s", "max_deflection_m",
                                                          "prism_thickness_m"};
    const std::initializer_list<const char*> axial_keys{"strain_rate_per_s", "max_strain"};
    if (kind == "bending") {
        lab.kind = LabKind::bending;
        lab.span_m = required(r, "lab.span_m", "m, between the supports, > 0", kPositive);
        if (lab.span_m >= lab.specimen_width_m && lab.specimen_width_m > 0.0)
            r.error_at("lab.span_m", "lab.span_m = " + number_text(lab.span_m) +
                                         " must be less than lab.specimen_width_m = " +
                                         number_text(lab.specimen_width_m) + " (the beam rests on both supports)");
        lab.loading_velocity_m_per_s =
            required(r, "lab.loading_velocity_m_per_s", "m/s, the loader's speed, > 0", kPositive);
        lab.max_deflection_m = required(r, "lab.max_deflection_m", "m, where the loading stops, > 0", kPositive);
        lab.prism_thickness_m =
            optional_or(r, "lab.prism_thickness_m", "m, the measured prism's thickness out of the plane, > 0",
                        kPositive, lab.prism_thickness_m);
        ignore_keys(r, "lab", axial_keys);
        ignore_keys(r, "lab", {"confining_pressures_Pa"});
        return lab;
    }
    if (kind == "biaxial" || kind == "tension") {
        lab.kind = kind == "biaxial" ? LabKind::biaxial : LabKind::tension;
        lab.strain_rate_per_s = required(r, "lab.strain_rate_per_s", "1/s, axial strain rate, > 0", kPositive);
        lab.max_strain = required(r, "lab.max_strain", "axial strain where the loading stops, in (0, 1)", kOpenUnit);
        ignore_keys(r, "lab", bending_keys);
        if (lab.kind == LabKind::biaxial) {
            lab.confining_pressures_Pa = required_array(r, "lab.confining_pressures_Pa",
                                                        "Pa, one test per confining pressure, each > 0", kPositive);
            // Friction and cohesion come from a line through the peaks: two
            // points fix it, a third shows how straight it is.
            if (r.has("lab.confining_pressures_Pa") && lab.confining_pressures_Pa.size() < 3)
                r.error_at("lab.confining_pressures_Pa", "lab.confining_pressures_Pa has " +
                                                             std::to_string(lab.confining_pressures_Pa.size()) +
                                                             " entries; a Mohr-Coulomb fit needs at least 3");
        } else {
            ignore_keys(r, "lab", {"confining_pressures_Pa"});
        }
        return lab;
    }
    ignore_keys(r, "lab", bending_keys);
    ignore_keys(r, "lab", axial_keys);
    ignore_keys(r, "lab", {"confining_pressures_Pa"});
    return lab;
}

// A lab test's bin is its mould.
BinSettings mould_of(const LabSettings& lab, double contact_friction_deg) {
    BinSettings bin;
    bin.width_m = lab.specimen_width_m;
    bin.depth_m = lab.specimen_height_m;
    bin.wall_friction_deg = contact_friction_deg;
    return bin;
}

BinSettings read_bin(TomlReader& r, double contact_friction_deg) {
    BinSettings bin;
    r.table("bin", "the soil bin's size", P::required);
    bin.width_m = required(r, "bin.width_m", "m, > 0", kPositive);
    bin.depth_m = required(r, "bin.depth_m", "m, > 0", kPositive);
    bin.wall_friction_deg = optional_or(r, "bin.wall_friction_deg", "degrees, disc-wall friction, in [0, 90)", kAngle,
                                        contact_friction_deg);
    return bin;
}

// A relative path is relative to the scenario file's folder.
fs::path resolve_beside(const fs::path& scenario_file, const fs::path& relative) {
    const fs::path p = relative.is_absolute() ? relative : fs::absolute(scenario_file).parent_path() / relative;
    return p.lexically_normal();
}

// A grown bed's keys. The random start must leave room for every disc: one
// by one at random, discs stop finding room near a covered share of 0.547
// (random sequential adsorption's jamming limit in 2D), and the placement
// slows long before; 0.5 keeps it quick. At full size the discs cannot
// cover more than the densest packing of equal discs, pi / sqrt(12) = 0.907.
void read_growth(TomlReader& r, PackingSettings& p) {
    constexpr double kDensest = 0.9069, kStartLimit = 0.5;
    p.solid_fraction =
        optional_or(r, "packing.solid_fraction", "share of the fill's area the discs cover at full size, in (0, 0.907)",
                    kOpenUnit, p.solid_fraction);
    if (p.solid_fraction >= kDensest)
        r.error_at("packing.solid_fraction", "packing.solid_fraction = " + number_text(p.solid_fraction) +
                                                 " must be below 0.907, the densest packing of discs");
    p.grow_start_ratio =
        optional_or(r, "packing.grow_start_ratio", "the start's radii as a share of the full radii, in (0, 1)",
                    kOpenUnit, p.grow_start_ratio);
    const double start_cover = p.solid_fraction * p.grow_start_ratio * p.grow_start_ratio;
    if (start_cover > kStartLimit)
        r.error_at("packing.grow_start_ratio",
                   "packing.grow_start_ratio = " + number_text(p.grow_start_ratio) + " with packing.solid_fraction = " +
                       number_text(p.solid_fraction) + " covers " + number_text(start_cover) +
                       " of the fill at the random start; it must be at most 0.5 (solid_fraction x ratio^2), "
                       "or the discs find no room");
    p.grow_s = optional_or(r, "packing.grow_s", "s, simulated time the radii take to grow, > 0", kPositive, p.grow_s);
}

// The keys shared by the generated packings (grown, lattice and rows); only
// the lattice has a spacing, only a grown bed the growth's keys.
void read_generated_packing(TomlReader& r, PackingSettings& p, double bin_depth_m) {
    auto fractions = r.number_array("packing.fractions", "number fraction of each element type, summing to 1");
    if (fractions) {
        p.fractions = *fractions;
        if (p.fractions.size() != p.diameters_m.size())
            r.error_at("packing.fractions", "packing.fractions has " + std::to_string(p.fractions.size()) +
                                                " entries but packing.diameters_m has " +
                                                std::to_string(p.diameters_m.size()));
        double sum = 0.0;
        for (std::size_t i = 0; i < p.fractions.size(); ++i) {
            sum += p.fractions[i];
            const std::string element = "packing.fractions[" + std::to_string(i) + "]";
            if (!kUnitInterval.holds(p.fractions[i]))
                r.error_at(element, element + " = " + number_text(p.fractions[i]) + " " + kUnitInterval.text);
        }
        if (std::abs(sum - 1.0) > 1e-6)
            r.error_at("packing.fractions", "packing.fractions sum to " + number_text(sum) + ", not 1");
    }
    if (p.kind == PackingKind::lattice)
        p.spacing_m = optional_or(r, "packing.spacing_m", "m, centre spacing in a row, > 0", kPositive, 0.0);
    p.fill_height_m =
        optional_or(r, "packing.fill_height_m", "m, height filled before settling, > 0", kPositive, 1.25 * bin_depth_m);
    p.settle_s = optional_or(r, "packing.settle_s", "s, longest settling time, >= 0", kNonNegative, 0.6);
    if (p.kind == PackingKind::grown) read_growth(r, p);
    ignore_keys(r, "packing", {"file"});
    if (p.kind != PackingKind::grown) ignore_keys(r, "packing", {"solid_fraction", "grow_start_ratio", "grow_s"});
}

void read_file_packing(TomlReader& r, PackingSettings& p, const fs::path& scenario_file) {
    if (const auto file = r.string("packing.file", "CSV of x_m, y_m, r_m, relative to the scenario's folder")) {
        p.file = resolve_beside(scenario_file, *file);
        std::error_code ec;
        if (!fs::is_regular_file(p.file, ec))
            r.error_at("packing.file",
                       "packing.file = \"" + *file + "\": no such file (looked for " + p.file.string() + ")");
    }
    p.settle_s = optional_or(r, "packing.settle_s", "s, longest settling time, >= 0", kNonNegative, 0.0);
    ignore_keys(r, "packing",
                {"fractions", "spacing_m", "fill_height_m", "solid_fraction", "grow_start_ratio", "grow_s"});
}

PackingSettings read_packing(TomlReader& r, double bin_depth_m, const fs::path& scenario_file) {
    PackingSettings p;
    r.table("packing", "the element types and how they are placed", P::required);
    const auto kind = read_kind(r, "packing.kind", "how discs are placed", {"grown", "lattice", "rows", "file"},
                                std::string("lattice"));
    p.diameters_m = required_array(r, "packing.diameters_m", "m, one per element type, each > 0", kPositive);
    p.masses_kg = required_array(r, "packing.masses_kg", "kg, one per element type, each > 0", kPositive);
    if (r.has("packing.masses_kg") && !p.masses_kg.empty() && p.masses_kg.size() != p.diameters_m.size())
        r.error_at("packing.masses_kg", "packing.masses_kg has " + std::to_string(p.masses_kg.size()) +
                                            " entries but packing.diameters_m has " +
                                            std::to_string(p.diameters_m.size()));
    if (kind == "grown" || kind == "lattice" || kind == "rows") {
        p.kind = kind == "grown" ? PackingKind::grown : kind == "lattice" ? PackingKind::lattice : PackingKind::rows;
        read_generated_packing(r, p, bin_depth_m);
    } else if (kind == "file") {
        p.kind = PackingKind::file;
        read_file_packing(r, p, scenario_file);
    } else {
        ignore_keys(r, "packing",
                    {"fractions", "spacing_m", "fill_height_m", "file", "settle_s", "solid_fraction",
                     "grow_start_ratio", "grow_s"});
    }
    p.settle_ke_per_disc_J =
        optional_or(r, "packing.settle_ke_per_disc_J", "J, settling ends below this mean kinetic energy per disc, > 0",
                    kPositive, p.settle_ke_per_disc_J);
    p.settle_damping_per_s = optional_or(r, "packing.settle_damping_per_s", "1/s, viscous damping while settling, >= 0",
                                         kNonNegative, p.settle_damping_per_s);
    p.settle_friction_deg =
        optional_or(r, "packing.settle_friction_deg", "deg, friction while settling (discs and walls), in [0, 90)",
                    kAngle, p.settle_friction_deg);
    return p;
}

// ---------------------------------------------------------------- tool shapes

double signed_double_area(const std::vector<Vec2>& v) {
    double sum = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) sum += cross(v[i], v[(i + 1) % v.size()]);
    return sum;
}

// Why `v` is not a strictly convex simple polygon, or nullopt. Every other
// vertex must lie strictly on the inner side of every edge: that refuses
// reflex and straight angles, repeated vertices and self-crossing stars.
std::optional<std::string> convexity_problem(const std::vector<Vec2>& v) {
    double min_x = v[0].x, max_x = v[0].x, min_y = v[0].y, max_y = v[0].y;
    for (const Vec2& p : v) {
        min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
        min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
    const double size_m = length(Vec2{max_x - min_x, max_y - min_y});
    const double tolerance_m2 = 1e-9 * size_m * size_m;  // relative, as cross products scale with size^2
    const double area2 = signed_double_area(v);
    if (!(std::abs(area2) > tolerance_m2)) return "has zero area (its vertices are collinear or repeated)";
    const double winding = area2 > 0.0 ? 1.0 : -1.0;
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = v[i], b = v[(i + 1) % n];
        for (std::size_t j = 0; j < n; ++j) {
            if (j == i || j == (i + 1) % n) continue;
            if (winding * cross(b - a, v[j] - a) <= tolerance_m2)
                return "is not convex: vertex " + std::to_string(j) + " " + point_text(v[j]) +
                       " m is not strictly inside the edge from vertex " + std::to_string(i) + " to vertex " +
                       std::to_string((i + 1) % n);
        }
    }
    return std::nullopt;
}

void read_polygon(TomlReader& r, const std::string& path, std::vector<ConvexPiece>& pieces) {
    const std::string key = path + ".vertices_m";
    auto vertices = r.vec2_array(key, "m, 3 to 8 vertices [[x, y], ...] of a convex polygon");
    if (!vertices) return;
    if (vertices->size() < 3 || vertices->size() > 8) {
        r.error_at(key, key + " has " + std::to_string(vertices->size()) + " vertices; a polygon needs 3 to 8");
        return;
    }
    if (const auto problem = convexity_problem(*vertices)) {
        r.error_at(key, key + ": the polygon " + *problem);
        return;
    }
    if (signed_double_area(*vertices) < 0.0) std::reverse(vertices->begin(), vertices->end());  // store CCW
    pieces.push_back({*vertices});
}

void read_arc(TomlReader& r, const std::string& path, std::vector<ConvexPiece>& pieces) {
    const std::string k = path + ".";
    const auto centre = r.vec2(k + "centre_m", "m, the arc's centre [x, y]");
    const auto radius = checked(r, k + "radius_m", "m, centre-line radius, > 0", kPositive, P::required);
    const auto thickness =
        checked(r, k + "thickness_m", "m, bar thickness, in (0, 2 radius_m)", kPositive, P::required);
    const auto start = checked(r, k + "start_deg", "degrees counter-clockwise from +x", kAny, P::required);
    const auto end = checked(r, k + "end_deg", "degrees counter-clockwise from +x", kAny, P::required);
    constexpr std::int64_t kMaxSegments = 1000;  // far more than any tool needs; refuses a typo's huge allocation
    std::int64_t segments = 16;
    bool segments_ok = !r.has(k + "segments");  // absent: the default; present: ok once checked
    if (const auto given = r.integer(k + "segments", "integer in [1, 1000], default 16", P::optional)) {
        segments = *given;
        segments_ok = segments >= 1 && segments <= kMaxSegments;
        if (!segments_ok)
            r.error_at(k + "segments", k + "segments = " + std::to_string(segments) + " must be in [1, 1000]");
    }

    bool ok = centre && radius && thickness && start && end && segments_ok;
    if (radius && thickness && !(*thickness < 2.0 * *radius)) {
        r.error_at(k + "thickness_m", k + "thickness_m = " + number_text(*thickness) + " must be less than 2 * " + k +
                                          "radius_m = " + number_text(2.0 * *radius));
        ok = false;
    }
    if (start && end) {
        const double sweep_deg = std::abs(*end - *start);
        if (!(sweep_deg > 0.0 && sweep_deg <= 360.0)) {
            r.error_at(k + "end_deg",
                       "|" + k + "end_deg - start_deg| = " + number_text(sweep_deg) + " degrees must be in (0, 360]");
            ok = false;
        } else if (segments_ok && !(sweep_deg / static_cast<double>(segments) < 180.0)) {
            r.error_at(k + "segments", k + "segments = " + std::to_string(segments) + ": each segment spans " +
                                           number_text(sweep_deg / static_cast<double>(segments)) +
                                           " degrees; it must be less than 180 to be convex");
            ok = false;
        }
    }
    if (!ok) return;
    const auto arc = arc_pieces(*centre, *radius, *thickness, *start, *end, static_cast<int>(segments));
    pieces.insert(pieces.end(), arc.begin(), arc.end());
}

void read_shape(TomlReader& r, const std::string& path, std::vector<ConvexPiece>& pieces) {
    const auto kind = read_kind(r, path + ".kind", "\"arc\" or \"polygon\"", {"arc", "polygon"});
    const std::initializer_list<const char*> arc_keys{"centre_m",  "radius_m", "thickness_m",
                                                      "start_deg", "end_deg",  "segments"};
    if (kind == "arc") {
        read_arc(r, path, pieces);
        ignore_keys(r, path, {"vertices_m"});
    } else if (kind == "polygon") {
        read_polygon(r, path, pieces);
        ignore_keys(r, path, arc_keys);
    } else {
        ignore_keys(r, path, arc_keys);
        ignore_keys(r, path, {"vertices_m"});
    }
}

// ---------------------------------------------------------------- tool motion

MotionSettings read_motion(TomlReader& r, const std::string& path) {
    MotionSettings m;  // kind fixed: a tool without [tools.motion] stays put
    if (!r.table(path, "how the tool moves", P::optional)) return m;
    const std::string k = path + ".";
    const auto kind = read_kind(r, k + "kind", "\"static\", \"sine\" or \"linear\"", {"static", "sine", "linear"},
                                std::string("static"));
    const char* start_hint = "s, when the motion starts (t0), >= 0";
    const char* duration_hint = "s, how long the motion lasts (T), > 0";
    if (kind == "sine") {
        m.kind = MotionKind::sine;
        m.amplitude_m = required(r, k + "amplitude_m", "m, displacement -A cos(2 pi f (t - t0)) in y, > 0", kPositive);
        m.frequency_Hz = required(r, k + "frequency_Hz", "Hz, > 0", kPositive);
        m.start_s = optional_or(r, k + "start_s", start_hint, kNonNegative, 0.0);
        m.duration_s = required(r, k + "duration_s", duration_hint, kPositive);
        // The tool rests at -A outside [t0, t0 + T]: a fractional cycle would
        // make it jump there in one step, with huge overlaps.
        const double cycles = m.frequency_Hz * m.duration_s;
        if (m.frequency_Hz > 0.0 && m.duration_s > 0.0 && std::fabs(cycles - std::round(cycles)) > 1e-4)
            r.error_at(k + "duration_s", k + "duration_s = " + number_text(m.duration_s) + " s is " +
                                             number_text(cycles) +
                                             " cycles of frequency_Hz; a sine motion must last a whole number of "
                                             "cycles so that it ends at its lowest point, -A, as it starts");
        ignore_keys(r, path, {"velocity_m_per_s"});
    } else if (kind == "linear") {
        m.kind = MotionKind::linear;
        m.velocity_m_per_s = r.vec2(k + "velocity_m_per_s", "m/s, [vx, vy]").value_or(Vec2{});
        m.start_s = optional_or(r, k + "start_s", start_hint, kNonNegative, 0.0);
        m.duration_s = required(r, k + "duration_s", duration_hint, kPositive);
        ignore_keys(r, path, {"amplitude_m", "frequency_Hz"});
    } else {
        ignore_keys(r, path, {"amplitude_m", "frequency_Hz", "start_s", "duration_s", "velocity_m_per_s"});
    }
    return m;
}

// ---------------------------------------------------------------- tools

struct ReadTool {
    ToolSettings tool;
    bool geometry_ok = false;  // shapes and motion read without error: its extent can be checked
};

ReadTool read_tool(TomlReader& r, std::size_t index, double default_friction_deg) {
    const std::string p = "tools[" + std::to_string(index) + "]";
    ReadTool out;
    if (const auto name = r.string(p + ".name", "the tool's name, unique")) {
        if (name->empty()) r.error_at(p + ".name", p + ".name must not be empty");
        out.tool.name = *name;
    }
    out.tool.friction_deg =
        optional_or(r, p + ".friction_deg", "degrees, disc-tool friction, in [0, 90)", kAngle, default_friction_deg);

    const std::size_t errors_before = r.errors().size();
    const std::string shapes = p + ".shapes";
    const std::size_t shape_count = r.table_array(shapes, "[[tools.shapes]], one or more convex shapes", P::required);
    if (shape_count == 0 && r.has(shapes) && r.errors().size() == errors_before)
        r.error_at(shapes, shapes + " is empty; a tool needs at least one shape");
    for (std::size_t s = 0; s < shape_count; ++s)
        read_shape(r, shapes + "[" + std::to_string(s) + "]", out.tool.pieces);
    out.tool.motion = read_motion(r, p + ".motion");
    out.geometry_ok = r.errors().size() == errors_before && !out.tool.pieces.empty();
    return out;
}

std::vector<ReadTool> read_tools(TomlReader& r, double default_friction_deg) {
    std::vector<ReadTool> tools;
    const std::size_t count = r.table_array("tools", "[[tools]], the moving tools", P::optional);
    std::map<std::string, std::size_t> index_of_name;
    for (std::size_t i = 0; i < count; ++i) {
        tools.push_back(read_tool(r, i, default_friction_deg));
        const std::string& name = tools.back().tool.name;
        if (name.empty()) continue;  // missing, mistyped or empty: reported already
        if (const auto [it, inserted] = index_of_name.emplace(name, i); !inserted) {
            const std::string key = "tools[" + std::to_string(i) + "].name";
            r.error_at(key,
                       key + " = \"" + name + "\" is already the name of tools[" + std::to_string(it->second) + "]");
        }
    }
    return tools;
}

// Offsets from the nominal position to check: the nominal one first (so that
// a tool that is out anyway is reported without a motion offset), then the
// motion's extremes. The tool's path is a segment between the extremes, so
// checking both checks the whole motion.
std::vector<Vec2> offsets_to_check_m(const MotionSettings& m) {
    switch (m.kind) {
        case MotionKind::sine: return {{0.0, 0.0}, {0.0, -m.amplitude_m}, {0.0, m.amplitude_m}};
        case MotionKind::linear: return {{0.0, 0.0}, m.duration_s * m.velocity_m_per_s};
        case MotionKind::fixed: break;
    }
    return {{0.0, 0.0}};
}

// How far `v` lies outside the bin (0 inside), and the rule it breaks.
struct Breach {
    double distance_m = 0.0;
    std::string rule;
};

Breach breach_of(Vec2 v, const BinSettings& bin) {
    const double half_width_m = 0.5 * bin.width_m;
    const double past_wall_m = std::abs(v.x) - half_width_m;
    const double below_floor_m = -bin.depth_m - v.y;
    if (past_wall_m <= 0.0 && below_floor_m <= 0.0) return {};
    if (past_wall_m >= below_floor_m) return {past_wall_m, "x must stay within ±" + mm_text(half_width_m) + " m"};
    return {below_floor_m, "y must stay above the floor at " + mm_text(-bin.depth_m) + " m"};
}

// Every vertex, over the whole motion, must stay between the side walls and
// above the floor; the tool may stick out above the surface. One message per
// tool, naming the vertex furthest out.
void check_tool_in_bin(TomlReader& r, std::size_t index, const ToolSettings& tool, const BinSettings& bin) {
    constexpr double kTolerance_m = 1e-12;  // a vertex exactly on a wall is inside
    Breach worst;
    Vec2 worst_vertex{}, worst_offset{};
    for (const Vec2 offset : offsets_to_check_m(tool.motion)) {
        for (const ConvexPiece& piece : tool.pieces) {
            for (const Vec2 nominal : piece.vertices_m) {
                Breach b = breach_of(nominal + offset, bin);
                // Strictly greater: of equal breaches, the nominal position's is named.
                if (b.distance_m > kTolerance_m && b.distance_m > worst.distance_m) {
                    worst = std::move(b);
                    worst_vertex = nominal + offset;
                    worst_offset = offset;
                }
            }
        }
    }
    if (worst.rule.empty()) return;
    const std::string p = "tools[" + std::to_string(index) + "]";
    std::string message =
        p + " '" + tool.name + "': vertex " + point_text(worst_vertex) + " m leaves the bin (" + worst.rule + ")";
    if (worst_offset.x != 0.0 || worst_offset.y != 0.0)
        message += " at motion offset " + point_text(worst_offset) + " m";
    r.error_at(p, message);
}

// ---------------------------------------------------------------- time step

// time_step_bounds needs positive springs and masses; without them the bound
// means nothing (and those keys have errors already).
bool bounds_are_defined(const Scenario& s) {
    const ContactSettings& c = s.contact;
    if (!(c.kn_N_per_m > 0.0 && c.kt_N_per_m > 0.0 && c.ks_N_per_m > 0.0)) return false;
    if (s.packing.masses_kg.empty()) return false;
    return std::all_of(s.packing.masses_kg.begin(), s.packing.masses_kg.end(), [](double m) { return m > 0.0; });
}

void check_time_step(TomlReader& r, const Scenario& s) {
    if (!(s.run.dt_s > 0.0) || !bounds_are_defined(s)) return;
    const TimeStepBounds bounds = time_step_bounds(s);
    if (s.run.dt_s <= bounds.governing_s) return;
    std::string message = "run.dt_s = " + number_text(s.run.dt_s) + " s is above the stable bound " +
                          printf_double("%.3g", bounds.governing_s) + " s (" + bounds.governing_name + ")";
    if (s.contact.damping == DampingScheme::explicit_paper && bounds.governing_s == bounds.explicit_damping_s)
        message += "; use contact.damping = \"implicit\" or a smaller run.dt_s";
    r.error_at("run.dt_s", message);
}

// ---------------------------------------------------------------- pipeline

Scenario read_scenario(const toml::table& table, const fs::path& file, std::set<std::string> overridden) {
    TomlReader r(table, file, std::move(overridden));
    Scenario s;
    s.source_file = fs::absolute(file).lexically_normal();
    s.name = read_name(r);
    s.description = r.string("description", "free text", P::optional).value_or("");
    s.contact = read_contact(r);  // first: the walls and tools default to its friction angle
    const bool lab_test = r.table("lab", "a laboratory test on a specimen of this soil", P::optional);
    s.run = read_run(r, lab_test);
    if (lab_test) {
        s.lab = read_lab(r);
        s.bin = mould_of(s.lab, s.contact.friction_deg);
        for (const char* table : {"bin", "tools"})
            if (r.has(table)) {
                r.mark_read(table);
                r.error_at(table, std::string(table) +
                                      ": a lab test has no bin and no tools: its mould is lab.specimen_width_m x "
                                      "lab.specimen_height_m, and its platens are placed around the specimen");
            }
    } else {
        s.bin = read_bin(r, s.contact.friction_deg);
    }
    s.packing = read_packing(r, s.bin.depth_m, file);
    const std::vector<ReadTool> tools = read_tools(r, s.contact.friction_deg);
    s.box2d = read_box2d(r);
    s.compare = read_compare(r);

    check_time_step(r, s);
    const bool bin_ok = s.bin.width_m > 0.0 && s.bin.depth_m > 0.0;
    for (std::size_t i = 0; i < tools.size(); ++i) {
        if (bin_ok && tools[i].geometry_ok) check_tool_in_bin(r, i, tools[i].tool, s.bin);
        s.tools.push_back(tools[i].tool);
    }
    s.run.snapshots_s = read_snapshots(r, s.run, s.tools);
    r.report_unknown_keys();
    if (!r.ok()) throw ScenarioError(r.errors());
    return s;
}

toml::table parse_toml(std::string_view text, const fs::path& file) {
    try {
        return toml::parse(text, file.string());
    } catch (const toml::parse_error& e) {
        const auto& at = e.source().begin;
        throw ScenarioError({file.string() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": " +
                             std::string(e.description())});
    }
}

// The table with the overrides applied, and the paths they set.
std::pair<toml::table, std::set<std::string>> prepare(std::string_view text, const fs::path& file,
                                                      const std::vector<std::string>& overrides) {
    toml::table table = parse_toml(text, file);
    std::set<std::string> overridden = apply_overrides(table, overrides);
    return {std::move(table), std::move(overridden)};
}

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> messages_in)
    : std::runtime_error(join_lines(messages_in)), messages(std::move(messages_in)) {}

std::string read_scenario_text(const fs::path& file) {
    std::error_code ec;
    if (fs::is_directory(file, ec))
        throw ScenarioError({file.string() + ": is a directory, not a scenario file (a .toml under scenarios/)"});
    if (!fs::is_regular_file(file, ec)) throw ScenarioError({file.string() + ": no such scenario file"});
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw ScenarioError({file.string() + ": cannot read the scenario file"});
    return text.str();
}

Scenario load_scenario(const fs::path& file, const std::vector<std::string>& overrides) {
    return load_scenario_from_string(read_scenario_text(file), file, overrides);
}

Scenario load_scenario_from_string(std::string_view toml_text, const fs::path& pretend_path,
                                   const std::vector<std::string>& overrides) {
    auto [table, overridden] = prepare(toml_text, pretend_path, overrides);
    return read_scenario(table, pretend_path, std::move(overridden));
}

toml::table resolved_scenario_table(const fs::path& file, const std::vector<std::string>& overrides) {
    return resolved_scenario_table_from_string(read_scenario_text(file), file, overrides);
}

std::string resolved_scenario_text(const std::string& file_as_given, const std::vector<std::string>& overrides) {
    std::ostringstream resolved;
    resolved << "# " << file_as_given << " as run";
    for (const std::string& o : overrides) resolved << ", --set " << o;
    resolved << "\n" << resolved_scenario_table(file_as_given, overrides) << "\n";
    return resolved.str();
}

toml::table resolved_scenario_table_from_string(std::string_view toml_text, const fs::path& pretend_path,
                                                const std::vector<std::string>& overrides) {
    toml::table table = prepare(toml_text, pretend_path, overrides).first;
    if (auto* packing = table["packing"].as_table()) {
        if (const auto* file = packing->get_as<std::string>("file"))
            packing->insert_or_assign("file", resolve_beside(pretend_path, file->get()).string());
    }
    return table;
}

}  // namespace soilbin
