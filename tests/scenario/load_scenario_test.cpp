// Loading scenarios: the paper's files give Table 2's values, every class of
// mistake gives a message naming the file, the key and (for values in the
// file) the line, and --set overrides are applied and validated the same way.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "geometry/arc_pieces.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/overrides.hpp"
#include "scenario/toml_reader.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {

const fs::path kSourceDir = SOILBIN_SOURCE_DIR;
const fs::path kInline = "inline.toml";  // the name inline scenarios pretend to have

// A valid scenario with one chisel; each error case below changes one thing.
const std::string kBase = R"(name = "inline"

[run]
duration_s = 0.5
dt_s = 4.0e-5

[bin]
width_m = 1.6
depth_m = 0.4

[packing]
diameters_m = [0.008, 0.007]
masses_kg = [0.0302, 0.0230]
fractions = [0.1, 0.9]

[contact]
kn_N_per_m = 9.0e5
kt_N_per_m = 6.75e5
ks_N_per_m = 9.0e4
friction_deg = 50.9
cohesion_N = 65.9
dc = 0.005

[[tools]]
name = "chisel"
  [[tools.shapes]]
  kind = "polygon"
  vertices_m = [[-0.025, -0.30], [0.025, -0.30], [0.025, -0.27], [-0.025, -0.27]]
  [tools.motion]
  kind = "sine"
  amplitude_m = 0.005
  frequency_Hz = 13.0
  duration_s = 1.0
)";

// `text` with its only occurrence of `from` replaced by `to`.
std::string with(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    REQUIRE(text.find(from, at + 1) == std::string::npos);
    return text.replace(at, from.size(), to);
}

// The 1-based line on which `needle` appears in `text` for the nth time.
int line_of(const std::string& text, const std::string& needle, int nth = 1) {
    std::size_t at = text.find(needle);
    for (int k = 1; k < nth && at != std::string::npos; ++k) at = text.find(needle, at + 1);
    REQUIRE(at != std::string::npos);
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

std::string at_line(const std::string& text, const std::string& needle) {
    return kInline.string() + ":" + std::to_string(line_of(text, needle)) + ": ";
}

// The messages of the ScenarioError that loading `text` must throw.
std::vector<std::string> errors_of(const std::string& text, const std::vector<std::string>& overrides = {},
                                   const fs::path& path = kInline) {
    try {
        load_scenario_from_string(text, path, overrides);
    } catch (const ScenarioError& e) {
        REQUIRE_FALSE(e.messages.empty());
        return e.messages;
    }
    FAIL("expected a ScenarioError");
    return {};
}

// The one message that contains every part (and its text, for failure output).
std::string message_with(const std::vector<std::string>& messages, const std::vector<std::string>& parts) {
    std::vector<std::string> matching;
    for (const auto& m : messages) {
        if (std::all_of(parts.begin(), parts.end(), [&](const std::string& p) { return m.find(p) != m.npos; }))
            matching.push_back(m);
    }
    INFO("messages:\n"
         << [&] {
                std::string all;
                for (const auto& m : messages) all += m + "\n";
                return all;
            }());
    REQUIRE(matching.size() == 1);
    return matching.front();
}

bool any_contains(const std::vector<std::string>& messages, const std::string& part) {
    return std::any_of(messages.begin(), messages.end(), [&](const std::string& m) { return m.find(part) != m.npos; });
}

double signed_area_m2(const ConvexPiece& piece) {
    const auto& v = piece.vertices_m;
    double sum = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) sum += cross(v[i], v[(i + 1) % v.size()]);
    return 0.5 * sum;
}

// Strictly convex and counter-clockwise: every turn is a left turn.
bool is_convex_ccw(const ConvexPiece& piece) {
    const auto& v = piece.vertices_m;
    const std::size_t n = v.size();
    if (n < 3) return false;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = v[i], b = v[(i + 1) % n], c = v[(i + 2) % n];
        if (!(cross(b - a, c - b) > 0.0)) return false;
    }
    return true;
}

struct Box {
    double min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
};

Box bounds_of(const ToolSettings& tool) {
    Box b;
    for (const auto& piece : tool.pieces) {
        for (const Vec2 p : piece.vertices_m) {
            b.min_x = std::min(b.min_x, p.x), b.max_x = std::max(b.max_x, p.x);
            b.min_y = std::min(b.min_y, p.y), b.max_y = std::max(b.max_y, p.y);
        }
    }
    return b;
}

// The paper scenarios' bed: grown with the soil's friction (docs/paper-reconstruction.md).
void check_paper_bed(const Scenario& s) {
    CHECK(s.packing.kind == PackingKind::grown);
    CHECK(s.packing.settle_friction_deg == Approx(50.9));
    CHECK(s.packing.settle_s == Approx(0.6));
    CHECK(s.packing.fill_height_m == Approx(0.43));
    CHECK(s.packing.solid_fraction == Approx(0.80));
    CHECK(s.packing.grow_start_ratio == Approx(0.7));
    CHECK(s.packing.grow_s == Approx(0.1));
}

void check_table2_soil(const Scenario& s) {
    CHECK(s.run.dt_s == Approx(4.0e-5));
    CHECK(s.run.seed == 1u);
    CHECK(s.run.gravity_m_per_s2 == Approx(9.81));
    CHECK(s.run.output_every_s == Approx(0.001));
    CHECK(s.run.global_damping_per_s == 0.0);
    CHECK(s.bin.wall_friction_deg == Approx(50.9));
    CHECK(s.packing.diameters_m == std::vector<double>{0.008, 0.007});
    CHECK(s.packing.masses_kg == std::vector<double>{0.0302, 0.0230});
    CHECK(s.packing.fractions == std::vector<double>{0.05, 0.95});  // reconstruction: docs/paper-reconstruction.md
    CHECK(s.contact.kn_N_per_m == Approx(9.0e5));
    CHECK(s.contact.kt_N_per_m == Approx(6.75e5));
    CHECK(s.contact.ks_N_per_m == Approx(9.0e4));
    CHECK(s.contact.friction_deg == Approx(50.9));
    CHECK(s.contact.cohesion_N == Approx(65.9));
    CHECK(s.contact.dc == Approx(0.005));
    CHECK(s.contact.eta_n_Ns_per_m < 0.0);  // derived later as sqrt(2 m_2 k)
    CHECK(s.contact.eta_s_Ns_per_m < 0.0);
    CHECK(s.contact.damping == DampingScheme::implicit_per_disc);
    for (const auto& tool : s.tools) {
        CHECK(tool.friction_deg == Approx(30.0));
        for (const auto& piece : tool.pieces) CHECK(is_convex_ccw(piece));
    }
}

void check_vibration(const MotionSettings& m, double start_s) {
    CHECK(m.kind == MotionKind::sine);
    CHECK(m.amplitude_m == Approx(0.005));  // 5 mm (section 2.2)
    CHECK(m.frequency_Hz == Approx(13.0));  // 13 Hz
    CHECK(m.start_s == Approx(start_s).margin(1e-12));
    CHECK(m.duration_s == Approx(1.0));
}

// The left shank: outer radius 0.315 m about (-0.40, 0), so its outer edge
// reaches x = -0.715 at the surface and y = -0.315 at the tip; the extension
// rises to y = 0.08.
void check_left_shank(const ToolSettings& tool) {
    CHECK(tool.name == "left-shank");
    REQUIRE(tool.pieces.size() == 17);  // 16 arc segments + the extension
    const Box b = bounds_of(tool);
    CHECK(b.min_x == Approx(-0.715));
    CHECK(b.max_x == Approx(-0.40).margin(1e-12));
    CHECK(b.min_y == Approx(-0.315));
    CHECK(b.max_y == Approx(0.08));
}

void check_right_shank(const ToolSettings& tool) {
    CHECK(tool.name == "right-shank");
    REQUIRE(tool.pieces.size() == 17);
    const Box b = bounds_of(tool);
    CHECK(b.min_x == Approx(0.40).margin(1e-12));
    CHECK(b.max_x == Approx(0.715));
    CHECK(b.min_y == Approx(-0.315));
    CHECK(b.max_y == Approx(0.08));
}

void check_chisel(const ToolSettings& tool, double start_s) {
    CHECK(tool.name == "chisel");
    REQUIRE(tool.pieces.size() == 1);
    const Box b = bounds_of(tool);
    CHECK(b.min_x == Approx(-0.025));
    CHECK(b.max_x == Approx(0.025));
    CHECK(b.min_y == Approx(-0.30));
    CHECK(b.max_y == Approx(-0.27));
    check_vibration(tool.motion, start_s);
}

}  // namespace

// ------------------------------------------------------------ paper scenarios

TEST_CASE("two-curved-shanks gives Table 2 and section 2.2", "[scenario]") {
    const fs::path file = kSourceDir / "scenarios/paper/two-curved-shanks.toml";
    const Scenario s = load_scenario(file);
    CHECK(s.name == "two-curved-shanks");
    CHECK(s.source_file.is_absolute());
    CHECK(s.source_file.filename() == "two-curved-shanks.toml");
    CHECK(s.run.duration_s == Approx(1.3));
    CHECK(s.bin.width_m == Approx(1.60));
    CHECK(s.bin.depth_m == Approx(0.40));
    check_paper_bed(s);
    check_table2_soil(s);
    REQUIRE(s.tools.size() == 2);
    check_left_shank(s.tools[0]);
    check_right_shank(s.tools[1]);
    check_vibration(s.tools[0].motion, 0.0);
    check_vibration(s.tools[1].motion, 0.0);
}

TEST_CASE("center-chisel has one chisel at the working depth", "[scenario]") {
    const Scenario s = load_scenario(kSourceDir / "scenarios/paper/center-chisel.toml");
    CHECK(s.name == "center-chisel");
    CHECK(s.run.duration_s == Approx(1.3));
    check_paper_bed(s);
    check_table2_soil(s);
    REQUIRE(s.tools.size() == 1);
    check_chisel(s.tools[0], 0.0);
}

TEST_CASE("curved-shanks-and-chisel vibrates the chisel after the shanks", "[scenario]") {
    const Scenario s = load_scenario(kSourceDir / "scenarios/paper/curved-shanks-and-chisel.toml");
    CHECK(s.name == "curved-shanks-and-chisel");
    CHECK(s.run.duration_s == Approx(2.3));
    check_paper_bed(s);
    check_table2_soil(s);
    REQUIRE(s.tools.size() == 3);
    check_left_shank(s.tools[0]);
    check_right_shank(s.tools[1]);
    check_vibration(s.tools[0].motion, 0.0);
    check_vibration(s.tools[1].motion, 0.0);
    check_chisel(s.tools[2], 1.0);
}

TEST_CASE("the small test bin loads", "[scenario]") {
    const Scenario s = load_scenario(kSourceDir / "scenarios/tests/small-bin.toml");
    CHECK(s.name == "small-bin");
    CHECK(s.bin.width_m == Approx(0.30));
    CHECK(s.bin.depth_m == Approx(0.12));
    CHECK(s.run.duration_s == Approx(0.2));
    CHECK(s.packing.settle_s == Approx(0.4));
    CHECK(s.packing.fill_height_m == Approx(0.15));
    check_table2_soil(s);
    REQUIRE(s.tools.size() == 1);
    const ToolSettings& shank = s.tools[0];
    CHECK(shank.name == "shank");
    REQUIRE(shank.pieces.size() == 9);  // 8 arc segments + the extension
    const Box b = bounds_of(shank);
    CHECK(b.min_x == Approx(-0.14));
    CHECK(b.min_y == Approx(-0.09));  // tip at -0.08, plus half the thickness
    CHECK(b.max_y == Approx(0.05));
    CHECK(shank.motion.duration_s == Approx(0.1538462));
}

// ------------------------------------------------------------ defaults

TEST_CASE("absent optional keys take their documented defaults", "[scenario]") {
    const Scenario s = load_scenario_from_string(kBase, kInline);
    CHECK(s.description.empty());
    CHECK(s.run.seed == 1u);
    CHECK(s.run.gravity_m_per_s2 == Approx(9.81));
    CHECK(s.run.output_every_s == Approx(1e-3));
    CHECK(s.run.global_damping_per_s == 0.0);
    CHECK(s.bin.wall_friction_deg == Approx(50.9));  // = contact.friction_deg
    CHECK(s.packing.kind == PackingKind::lattice);
    CHECK(s.packing.spacing_m == 0.0);
    CHECK(s.packing.fill_height_m == Approx(1.25 * 0.4));
    CHECK(s.packing.settle_s == Approx(0.6));
    CHECK(s.packing.settle_ke_per_disc_J == Approx(1e-8));
    CHECK(s.packing.settle_damping_per_s == Approx(10.0));
    CHECK(s.contact.eta_n_Ns_per_m == -1.0);
    CHECK(s.contact.eta_t_Ns_per_m == -1.0);
    CHECK(s.contact.eta_s_Ns_per_m == -1.0);
    CHECK(s.contact.damping == DampingScheme::implicit_per_disc);
    CHECK(s.contact.joints == bonds::NormalJoints::fig5);
    REQUIRE(s.tools.size() == 1);
    CHECK(s.tools[0].friction_deg == Approx(50.9));  // = contact.friction_deg
    CHECK(s.tools[0].motion.start_s == 0.0);
}

TEST_CASE("snapshots default to the start, the quarter points of each motion and the end of the run",
          "[scenario][snapshots]") {
    const auto check_times = [](const Scenario& s, const std::vector<double>& expected) {
        REQUIRE(s.run.snapshots_s.size() == expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) CHECK(s.run.snapshots_s[i] == Approx(expected[i]));
    };
    // kBase: a 0.5 s run whose chisel vibrates for 1.0 s: its quarter point, then the end (= its half point).
    check_times(load_scenario_from_string(kBase, kInline), {0.0, 0.25, 0.5});
    check_times(load_scenario_from_string(with(kBase, "duration_s = 0.5", "duration_s = 1.3"), kInline),
                {0.0, 0.25, 0.5, 0.75, 1.0, 1.3});
    // The shanks vibrate from 0 to 1.0 s, the chisel from 1.0 to 2.0 s.
    check_times(load_scenario(kSourceDir / "scenarios/paper/curved-shanks-and-chisel.toml"),
                {0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.3});
    // Without a moving tool: the start and the end.
    check_times(load_scenario_from_string(with(kBase, "kind = \"sine\"", "kind = \"static\""), kInline), {0.0, 0.5});
}

TEST_CASE("given snapshot times are kept, and must be increasing and within the run", "[scenario][snapshots]") {
    const std::string given = with(kBase, "dt_s = 4.0e-5", "dt_s = 4.0e-5\nsnapshots_s = [0.1, 0.25, 0.5]");
    CHECK(load_scenario_from_string(given, kInline).run.snapshots_s == std::vector<double>{0.1, 0.25, 0.5});
    const std::string none = with(kBase, "dt_s = 4.0e-5", "dt_s = 4.0e-5\nsnapshots_s = []");
    CHECK(load_scenario_from_string(none, kInline).run.snapshots_s.empty());

    const std::string late = with(kBase, "dt_s = 4.0e-5", "dt_s = 4.0e-5\nsnapshots_s = [0.1, 0.7]");
    message_with(errors_of(late), {at_line(late, "snapshots_s"),
                                   "run.snapshots_s[1] = 0.7 must be in [0, "
                                   "run.duration_s = 0.5]"});
    const std::string back = with(kBase, "dt_s = 4.0e-5", "dt_s = 4.0e-5\nsnapshots_s = [0.3, 0.2]");
    message_with(errors_of(back), {"run.snapshots_s[1] = 0.2 must be at least 1 ms after run.snapshots_s[0] = 0.3"});
    const std::string same_ms = with(kBase, "dt_s = 4.0e-5", "dt_s = 4.0e-5\nsnapshots_s = [0.3, 0.3004]");
    message_with(errors_of(same_ms), {"run.snapshots_s[1]", "named by the millisecond"});
}

TEST_CASE("integers are accepted where a number is expected", "[scenario]") {
    const Scenario s = load_scenario_from_string(with(kBase, "duration_s = 0.5", "duration_s = 2"), kInline);
    CHECK(s.run.duration_s == 2.0);
}

TEST_CASE("a tool without a motion table is static", "[scenario]") {
    const std::string text = with(kBase, R"(  [tools.motion]
  kind = "sine"
  amplitude_m = 0.005
  frequency_Hz = 13.0
  duration_s = 1.0
)",
                                  "");
    const Scenario s = load_scenario_from_string(text, kInline);
    CHECK(s.tools[0].motion.kind == MotionKind::fixed);
}

TEST_CASE("given dashpots and the explicit scheme are read", "[scenario]") {
    const std::string text = with(kBase, "dc = 0.005", "dc = 0.005\neta_n_Ns_per_m = 150\neta_s_Ns_per_m = 0\n");
    const Scenario s = load_scenario_from_string(text, kInline);
    CHECK(s.contact.eta_n_Ns_per_m == 150.0);
    CHECK(s.contact.eta_t_Ns_per_m == -1.0);
    CHECK(s.contact.eta_s_Ns_per_m == 0.0);
}

TEST_CASE("contact.joints is read: Fig. 5's joints or the linear law", "[scenario][joints]") {
    const Scenario linear =
        load_scenario_from_string(with(kBase, "dc = 0.005", "dc = 0.005\njoints = \"linear\"\n"), kInline);
    CHECK(linear.contact.joints == bonds::NormalJoints::linear);
    const Scenario fig5 =
        load_scenario_from_string(with(kBase, "dc = 0.005", "dc = 0.005\njoints = \"fig5\"\n"), kInline);
    CHECK(fig5.contact.joints == bonds::NormalJoints::fig5);
    const Scenario set = load_scenario_from_string(kBase, kInline, {"contact.joints=linear"});
    CHECK(set.contact.joints == bonds::NormalJoints::linear);
}

TEST_CASE("a contact.joints other than fig5 or linear names the key and the choices", "[scenario][errors][joints]") {
    SECTION("a wrong word") {
        const std::string text = with(kBase, "dc = 0.005", "dc = 0.005\njoints = \"fig 5\"\n");
        const std::string m = message_with(errors_of(text), {"contact.joints"});
        CHECK(m == at_line(text, "\"fig 5\"") +
                       "contact.joints = \"fig 5\" is not one of \"fig5\", \"linear\" (did you mean \"fig5\"?)");
    }
    SECTION("not a string") {
        const std::string text = with(kBase, "dc = 0.005", "dc = 0.005\njoints = 5\n");
        message_with(errors_of(text), {"contact.joints"});
    }
}

// ------------------------------------------------------------ error classes

TEST_CASE("a TOML syntax error names the file, line and column", "[scenario][errors]") {
    const std::string text = with(kBase, "dt_s = 4.0e-5", "dt_s = = 4.0e-5");
    const auto messages = errors_of(text);
    REQUIRE(messages.size() == 1);
    CHECK(messages[0].rfind(kInline.string() + ":" + std::to_string(line_of(text, "dt_s = =")) + ":", 0) == 0);
}

TEST_CASE("a missing required key is named with its meaning", "[scenario][errors]") {
    const auto messages = errors_of(with(kBase, "dc = 0.005", ""));
    const std::string m = message_with(messages, {"missing required key 'contact.dc'"});
    CHECK(m == "inline.toml: missing required key 'contact.dc' (coefficient for tensile failure, in (0, 1))");
}

TEST_CASE("a missing table is reported once, not key by key", "[scenario][errors]") {
    const std::string text = with(kBase, "[bin]\nwidth_m = 1.6\ndepth_m = 0.4\n", "");
    const auto messages = errors_of(text);
    message_with(messages, {"inline.toml: missing required table [bin]"});
    CHECK_FALSE(any_contains(messages, "bin.width_m"));
}

TEST_CASE("a wrong type names the key, its line, what was expected and what was found", "[scenario][errors]") {
    const std::string text = with(kBase, "kn_N_per_m = 9.0e5", "kn_N_per_m = \"abc\"");
    const auto messages = errors_of(text);
    const std::string m = message_with(messages, {"contact.kn_N_per_m"});
    CHECK(m.rfind(at_line(text, "kn_N_per_m"), 0) == 0);
    CHECK_THAT(m, Catch::Contains("expected a number (N/m"));
    CHECK_THAT(m, Catch::EndsWith("got string \"abc\""));
}

TEST_CASE("a wrong element type in an array names the element", "[scenario][errors]") {
    const std::string text = with(kBase, "masses_kg = [0.0302, 0.0230]", "masses_kg = [0.0302, true]");
    const std::string m = message_with(errors_of(text), {"packing.masses_kg[1]"});
    CHECK(m.rfind(at_line(text, "masses_kg"), 0) == 0);
    CHECK_THAT(m, Catch::Contains("got boolean true"));
}

TEST_CASE("a value out of range names the key, its line and the rule", "[scenario][errors]") {
    SECTION("run.duration_s > 0") {
        const std::string text = with(kBase, "duration_s = 0.5", "duration_s = -1");
        const std::string m = message_with(errors_of(text), {"run.duration_s"});
        CHECK(m == at_line(text, "duration_s = -1") + "run.duration_s = -1 must be > 0");
    }
    SECTION("contact.dc inside (0, 1)") {
        const std::string text = with(kBase, "dc = 0.005", "dc = 1");
        const std::string m = message_with(errors_of(text), {"contact.dc"});
        CHECK(m == at_line(text, "dc = 1") + "contact.dc = 1 must be strictly inside (0, 1)");
    }
    SECTION("contact.friction_deg in [0, 90)") {
        const std::string text = with(kBase, "friction_deg = 50.9", "friction_deg = 90");
        message_with(errors_of(text),
                     {at_line(text, "friction_deg = 90"), "contact.friction_deg = 90 must be in [0, 90)"});
    }
    SECTION("run.seed >= 0") {
        const std::string text = with(kBase, "dt_s = 4.0e-5", "dt_s = 4.0e-5\nseed = -3");
        message_with(errors_of(text), {at_line(text, "seed = -3"), "run.seed = -3 must be >= 0"});
    }
    SECTION("packing.masses_kg each > 0") {
        const std::string text = with(kBase, "masses_kg = [0.0302, 0.0230]", "masses_kg = [0.0302, 0]");
        message_with(errors_of(text), {at_line(text, "masses_kg"), "packing.masses_kg[1] = 0 must be > 0"});
    }
}

TEST_CASE("a grown bed that cannot be made is refused, naming the key", "[scenario][errors][packing]") {
    const std::string grown = with(kBase, "fractions = [0.1, 0.9]", "fractions = [0.1, 0.9]\nkind = \"grown\"");
    CHECK(load_scenario_from_string(grown, kInline, {}).packing.kind == PackingKind::grown);
    SECTION("no packing of discs covers 95% of the plane") {
        const std::string text = with(grown, "kind = \"grown\"", "kind = \"grown\"\nsolid_fraction = 0.95");
        message_with(errors_of(text), {at_line(text, "solid_fraction"), "packing.solid_fraction = 0.95",
                                       "below 0.907, the densest packing of discs"});
    }
    SECTION("a random start covering more than half the fill finds no room") {
        // 0.84 x 0.8^2 = 0.538 of the fill at the start.
        const std::string text = with(grown, "kind = \"grown\"", "kind = \"grown\"\ngrow_start_ratio = 0.8");
        message_with(errors_of(text), {at_line(text, "grow_start_ratio"), "packing.grow_start_ratio = 0.8",
                                       "covers 0.5376", "at most 0.5"});
    }
    SECTION("the growth keys belong to a grown bed; another kind ignores them") {
        const std::string text = with(kBase, "fractions = [0.1, 0.9]", "fractions = [0.1, 0.9]\nsolid_fraction = 0.95");
        CHECK_NOTHROW(load_scenario_from_string(text, kInline, {}));
    }
    SECTION("an unknown kind names the choices") {
        const std::string text = with(kBase, "fractions = [0.1, 0.9]", "fractions = [0.1, 0.9]\nkind = \"crystal\"");
        message_with(errors_of(text), {at_line(text, "kind = \"crystal\""), "packing.kind", "grown", "lattice"});
    }
}

TEST_CASE("a time step above the stable bound names the bound", "[scenario][errors]") {
    const std::string text = with(kBase, "dt_s = 4.0e-5", "dt_s = 5e-4");
    const std::string m = message_with(errors_of(text), {"run.dt_s"});
    CHECK(m == at_line(text, "dt_s = 5e-4") + "run.dt_s = 5e-4 s is above the stable bound 7.43e-05 s (eq. 11)");
}

TEST_CASE("the packing arrays must agree", "[scenario][errors]") {
    SECTION("lengths") {
        const std::string text = with(kBase, "fractions = [0.1, 0.9]", "fractions = [1.0]");
        message_with(errors_of(text),
                     {at_line(text, "fractions"), "packing.fractions has 1 entries but packing.diameters_m has 2"});
    }
    SECTION("fractions sum to 1") {
        const std::string text = with(kBase, "fractions = [0.1, 0.9]", "fractions = [0.2, 0.9]");
        message_with(errors_of(text), {at_line(text, "fractions"), "packing.fractions sum to 1.1"});
    }
}

TEST_CASE("a packing file is resolved beside the scenario and must exist", "[scenario][errors]") {
    const fs::path pretend = kSourceDir / "scenarios/tests/inline.toml";
    SECTION("existing: stored absolute, settling defaults to 0, lattice keys ignored") {
        // Any existing file will do: the packing code, not the loader, reads it.
        const std::string text =
            with(kBase, "fractions = [0.1, 0.9]", "kind = \"file\"\nfile = \"small-bin.toml\"\nfractions = [0.1, 0.9]");
        const Scenario s = load_scenario_from_string(text, pretend);
        CHECK(s.packing.kind == PackingKind::file);
        CHECK(s.packing.file.is_absolute());
        CHECK(fs::equivalent(s.packing.file, kSourceDir / "scenarios/tests/small-bin.toml"));
        CHECK(s.packing.settle_s == 0.0);
    }
    SECTION("missing") {
        const std::string text =
            with(kBase, "fractions = [0.1, 0.9]", "kind = \"file\"\nfile = \"no-such-packing.csv\"");
        const auto messages = errors_of(text, {}, pretend);
        const std::string m = message_with(messages, {"packing.file"});
        CHECK_THAT(m, Catch::StartsWith(pretend.string() + ":" + std::to_string(line_of(text, "no-such-packing"))));
        CHECK_THAT(m, Catch::Contains("no such file"));
    }
}

TEST_CASE("an unknown key is reported with the nearest valid name", "[scenario][errors]") {
    SECTION("a misspelt key") {
        const std::string text = with(kBase, "kn_N_per_m = 9.0e5", "kn_N_per_mm = 9.0e5");
        const auto messages = errors_of(text);
        const std::string m = message_with(messages, {"unknown key"});
        CHECK(m ==
              at_line(text, "kn_N_per_mm") + "unknown key 'contact.kn_N_per_mm' (did you mean 'contact.kn_N_per_m'?)");
        message_with(messages, {"missing required key 'contact.kn_N_per_m'"});
    }
    SECTION("a misspelt table") {
        const std::string text = with(kBase, "[bin]", "[bni]");
        message_with(errors_of(text), {at_line(text, "[bni]"), "unknown key 'bni' (did you mean 'bin'?)"});
    }
    SECTION("inside an array of tables") {
        const std::string text = with(kBase, "frequency_Hz = 13.0", "frequency_Hz = 13.0\n  frequncy_Hz = 13.0");
        message_with(errors_of(text), {at_line(text, "frequncy_Hz"),
                                       "unknown key 'tools[0].motion.frequncy_Hz' (did you mean "
                                       "'tools[0].motion.frequency_Hz'?)"});
    }
    SECTION("nothing near it") {
        const std::string text = with(kBase, "dc = 0.005", "dc = 0.005\nzzzzzzzzz = 1");
        const std::string m = message_with(errors_of(text), {"unknown key 'contact.zzzzzzzzz'"});
        CHECK_THAT(m, !Catch::Contains("did you mean"));
    }
}

TEST_CASE("a wrong kind suggests the nearest choice", "[scenario][errors]") {
    const std::string text = with(kBase, "kind = \"sine\"", "kind = \"sin\"");
    const std::string m = message_with(errors_of(text), {"tools[0].motion.kind"});
    CHECK(m ==
          at_line(text, "\"sin\"") +
              "tools[0].motion.kind = \"sin\" is not one of \"static\", \"sine\", \"linear\" (did you mean \"sine\"?)");
}

TEST_CASE("every error in a file is reported at once", "[scenario][errors]") {
    std::string text = with(kBase, "duration_s = 0.5", "duration_s = 0");
    text = with(text, "kn_N_per_m = 9.0e5", "kn_N_per_m = \"stiff\"");
    text = with(text, "cohesion_N = 65.9", "cohesion_N = 65.9\ncohesoin_N = 1");
    const auto messages = errors_of(text);
    CHECK(messages.size() == 3);
    message_with(messages, {"run.duration_s = 0 must be > 0"});
    message_with(messages, {"contact.kn_N_per_m: expected a number"});
    message_with(messages, {"unknown key 'contact.cohesoin_N' (did you mean 'contact.cohesion_N'?)"});
}

TEST_CASE("ScenarioError::what joins the messages with newlines", "[scenario][errors]") {
    const ScenarioError e({"a: one", "b: two"});
    CHECK(std::string(e.what()) == "a: one\nb: two");
}

TEST_CASE("a missing scenario file is a ScenarioError", "[scenario][errors]") {
    const fs::path missing = kSourceDir / "scenarios/no-such-scenario.toml";
    CHECK_THROWS_WITH(load_scenario(missing), Catch::Contains("no-such-scenario.toml") && Catch::Contains("no such"));
}

// ------------------------------------------------------------ tools

TEST_CASE("a tool must stay inside the bin over its whole motion", "[scenario][tools]") {
    SECTION("past a side wall") {
        const std::string text = with(kBase, "[[-0.025, -0.30], [0.025, -0.30]", "[[0.78, -0.30], [0.82, -0.30]");
        const std::string m = message_with(errors_of(text), {"tools[0] 'chisel'"});
        CHECK_THAT(m, Catch::StartsWith(at_line(text, "[[tools]]")));
        CHECK_THAT(m, Catch::EndsWith(
                          "tools[0] 'chisel': vertex (0.820, -0.300) m leaves the bin (x must stay within ±0.800 m)"));
    }
    SECTION("through the floor at the bottom of the stroke") {
        // The chisel's bottom at -0.398 m is inside, but 5 mm below that is not.
        const std::string text = with(kBase, "[[-0.025, -0.30], [0.025, -0.30]", "[[-0.025, -0.398], [0.025, -0.398]");
        const std::string m = message_with(errors_of(text), {"tools[0] 'chisel'"});
        CHECK_THAT(m, Catch::Contains("y must stay above the floor at -0.400 m"));
        CHECK_THAT(m, Catch::Contains("motion offset (0.000, -0.005) m"));
    }
    SECTION("at the end of a linear motion") {
        const std::string text = with(kBase, R"(kind = "sine"
  amplitude_m = 0.005
  frequency_Hz = 13.0)",
                                      R"(kind = "linear"
  velocity_m_per_s = [1.0, 0.0])");
        const std::string m = message_with(errors_of(text), {"tools[0] 'chisel'"});
        CHECK_THAT(m, Catch::EndsWith("vertex (1.025, -0.300) m leaves the bin (x must stay within ±0.800 m) at motion "
                                      "offset (1.000, 0.000) m"));
    }
    SECTION("above the surface is allowed") {
        const std::string text = with(kBase, "[-0.025, -0.27]]", "[-0.025, 0.5]]");
        CHECK_NOTHROW(load_scenario_from_string(with(text, "[0.025, -0.27]", "[0.025, 0.5]"), kInline));
    }
}

TEST_CASE("polygons must be convex and are stored counter-clockwise", "[scenario][tools]") {
    const std::string square = "[[-0.025, -0.30], [0.025, -0.30], [0.025, -0.27], [-0.025, -0.27]]";
    auto with_vertices = [&](const std::string& vertices) { return with(kBase, square, vertices); };
    SECTION("clockwise input is reversed") {
        const Scenario s = load_scenario_from_string(
            with_vertices("[[-0.025, -0.27], [0.025, -0.27], [0.025, -0.30], [-0.025, -0.30]]"), kInline);
        REQUIRE(s.tools[0].pieces.size() == 1);
        CHECK(is_convex_ccw(s.tools[0].pieces[0]));
        CHECK(signed_area_m2(s.tools[0].pieces[0]) == Approx(0.05 * 0.03));
    }
    SECTION("non-convex") {
        const std::string text =
            with_vertices("[[-0.025, -0.30], [0.025, -0.30], [0.0, -0.29], [0.025, -0.27], [-0.025, -0.27]]");
        message_with(errors_of(text),
                     {at_line(text, "vertices_m"), "tools[0].shapes[0].vertices_m: the polygon is not convex"});
    }
    SECTION("zero area") {
        const std::string text = with_vertices("[[0.0, -0.30], [0.01, -0.30], [0.02, -0.30]]");
        message_with(errors_of(text), {"tools[0].shapes[0].vertices_m: the polygon has zero area"});
    }
    SECTION("self-crossing") {
        const std::string text = with_vertices("[[-0.025, -0.30], [0.025, -0.27], [0.025, -0.30], [-0.025, -0.27]]");
        message_with(errors_of(text), {"tools[0].shapes[0].vertices_m: the polygon"});
    }
    SECTION("too few vertices") {
        const std::string text = with_vertices("[[0.0, -0.30], [0.01, -0.30]]");
        message_with(errors_of(text), {"tools[0].shapes[0].vertices_m has 2 vertices; a polygon needs 3 to 8"});
    }
    SECTION("a vertex that is not a point") {
        const std::string text = with_vertices("[[0.0, -0.30], [0.01, -0.30], [0.01]]");
        message_with(errors_of(text),
                     {at_line(text, "vertices_m"), "tools[0].shapes[0].vertices_m[2]: expected a point [x, y]"});
    }
}

TEST_CASE("arc shapes are checked before they are built", "[scenario][tools]") {
    const std::string arc = R"(kind = "arc"
  centre_m = [0.0, 0.0]
  radius_m = 0.1
  thickness_m = 0.02
  start_deg = 180.0
  end_deg = 270.0)";
    const std::string polygon =
        "kind = \"polygon\"\n  vertices_m = [[-0.025, -0.30], [0.025, -0.30], [0.025, -0.27], [-0.025, -0.27]]";
    const std::string text = with(kBase, polygon, arc);
    SECTION("valid: 16 segments by default") {
        const Scenario s = load_scenario_from_string(text, kInline);
        CHECK(s.tools[0].pieces.size() == 16);
    }
    SECTION("too thick") {
        const std::string bad = with(text, "thickness_m = 0.02", "thickness_m = 0.2");
        message_with(errors_of(bad),
                     {at_line(bad, "thickness_m"),
                      "tools[0].shapes[0].thickness_m = 0.2 must be less than 2 * tools[0].shapes[0].radius_m = 0.2"});
    }
    SECTION("no sweep") {
        const std::string bad = with(text, "end_deg = 270.0", "end_deg = 180.0");
        message_with(errors_of(bad), {at_line(bad, "end_deg"), "must be in (0, 360]"});
    }
    SECTION("segments too wide to be convex") {
        const std::string bad = with(text, "end_deg = 270.0", "end_deg = 270.0\n  segments = 0");
        message_with(errors_of(bad),
                     {at_line(bad, "segments"), "tools[0].shapes[0].segments = 0 must be in [1, 1000]"});
        const std::string wide =
            with(text, "start_deg = 180.0\n  end_deg = 270.0", "start_deg = 0.0\n  end_deg = 360.0\n  segments = 2");
        message_with(errors_of(wide), {"each segment spans 180 degrees"});
    }
    SECTION("a polygon's key in an arc is ignored, a misspelt one is not") {
        CHECK_NOTHROW(
            load_scenario_from_string(with(text, "radius_m = 0.1", "radius_m = 0.1\n  vertices_m = 3"), kInline));
        const std::string bad = with(text, "radius_m = 0.1", "radius_m = 0.1\n  radius_mm = 0.1");
        message_with(errors_of(bad), {"did you mean 'tools[0].shapes[0].radius_m'?"});
    }
}

TEST_CASE("tool names are required and unique", "[scenario][tools]") {
    const std::string tool = kBase.substr(kBase.find("[[tools]]"));
    SECTION("duplicate") {
        const std::string text = kBase + "\n" + tool;
        const std::string m = message_with(errors_of(text), {"tools[1].name"});
        CHECK_THAT(m, Catch::EndsWith("tools[1].name = \"chisel\" is already the name of tools[0]"));
        CHECK_THAT(m, Catch::StartsWith(kInline.string() + ":" + std::to_string(line_of(text, "name = \"chisel\"", 2)) +
                                        ": "));
    }
    SECTION("missing") {
        const std::string text = with(kBase, "name = \"chisel\"\n", "");
        message_with(errors_of(text), {"inline.toml: missing required key 'tools[0].name'"});
    }
    SECTION("a tool needs a shape") {
        const std::string text = with(kBase,
                                      "[[tools.shapes]]\n  kind = \"polygon\"\n  vertices_m = [[-0.025, -0.30], "
                                      "[0.025, -0.30], [0.025, -0.27], [-0.025, -0.27]]\n",
                                      "");
        message_with(errors_of(text), {"missing required key 'tools[0].shapes'"});
    }
}

TEST_CASE("the scenario name must be a folder name", "[scenario][errors]") {
    const std::string text = with(kBase, "name = \"inline\"", "name = \"../escape\"");
    message_with(errors_of(text), {at_line(text, "../escape"), "name = \"../escape\" must be a non-empty folder name"});
}

// ------------------------------------------------------------ --set overrides

TEST_CASE("an override with --set changes a value", "[scenario][overrides]") {
    const fs::path file = kSourceDir / "scenarios/paper/two-curved-shanks.toml";
    const Scenario s = load_scenario(file, {"run.duration_s=0.1", "tools[0].motion.amplitude_m = 0.004",
                                            "contact.damping=implicit", "packing.fractions=[0.5, 0.5]"});
    CHECK(s.run.duration_s == Approx(0.1));
    CHECK(s.tools[0].motion.amplitude_m == Approx(0.004));
    CHECK(s.tools[1].motion.amplitude_m == Approx(0.005));
    CHECK(s.packing.fractions == std::vector<double>{0.5, 0.5});
}

TEST_CASE("overrides with --set are validated like file values, and say so", "[scenario][overrides]") {
    SECTION("out of range") {
        const auto messages = errors_of(kBase, {"contact.dc=2"});
        CHECK(message_with(messages, {"contact.dc"}) ==
              "inline.toml (from --set): contact.dc = 2 must be strictly inside (0, 1)");
    }
    SECTION("wrong type: a bare word is a string") {
        const std::string m = message_with(errors_of(kBase, {"contact.kn_N_per_m=abc"}), {"contact.kn_N_per_m"});
        CHECK(m ==
              "inline.toml (from --set): contact.kn_N_per_m: expected a number "
              "(N/m, normal spring in compression k_np (eq. 2), > 0), got string \"abc\"");
    }
    SECTION("a misspelt key") {
        const std::string m = message_with(errors_of(kBase, {"run.duraton_s=1"}), {"unknown key"});
        CHECK(m == "inline.toml (from --set): unknown key 'run.duraton_s' (did you mean 'run.duration_s'?)");
    }
    SECTION("an array element") {
        const std::string m =
            message_with(errors_of(kBase, {"packing.diameters_m[1]=-0.007"}), {"packing.diameters_m[1]"});
        CHECK(m == "inline.toml (from --set): packing.diameters_m[1] = -0.007 must be > 0");
    }
    SECTION("values not overridden keep their line") {
        const std::string text = with(kBase, "duration_s = 0.5", "duration_s = -1");
        const auto messages = errors_of(text, {"contact.dc=2"});
        message_with(messages, {at_line(text, "duration_s = -1"), "run.duration_s"});
        message_with(messages, {"(from --set)", "contact.dc"});
    }
}

TEST_CASE("bad --set syntax is a ScenarioError", "[scenario][overrides]") {
    CHECK_THROWS_AS(load_scenario_from_string(kBase, kInline, {"run.duration_s"}), ScenarioError);
    CHECK_THROWS_WITH(load_scenario_from_string(kBase, kInline, {"run.duration_s"}),
                      Catch::Contains("--set 'run.duration_s': expected KEY=VALUE"));
    CHECK_THROWS_WITH(load_scenario_from_string(kBase, kInline, {"run..x=1"}), Catch::Contains("bad key path"));
    CHECK_THROWS_WITH(load_scenario_from_string(kBase, kInline, {"run.duration_s.x=1"}),
                      Catch::Contains("'run.duration_s' holds floating-point 0.5, not a table"));
    CHECK_THROWS_WITH(load_scenario_from_string(kBase, kInline, {"tools[3].name=x"}),
                      Catch::Contains("index 3 is out of range: the array has 1 entries"));
}

TEST_CASE("apply_override creates what is missing and returns the canonical path", "[scenario][overrides]") {
    toml::table root = toml::parse("[run]\nduration_s = 1.0\n[[tools]]\nname = \"a\"\n");
    CHECK(apply_override(root, " run.duration_s = 0.25 ") == "run.duration_s");
    CHECK(root["run"]["duration_s"].value<double>() == 0.25);
    CHECK(apply_override(root, "a.b.c=\"x y\"") == "a.b.c");
    CHECK(root["a"]["b"]["c"].value<std::string>() == "x y");
    CHECK(apply_override(root, "tools[0].motion.kind=sine") == "tools[0].motion.kind");
    CHECK(root["tools"][0]["motion"]["kind"].value<std::string>() == "sine");
    CHECK(apply_override(root, "tools[1].name=b") == "tools[1].name");  // an index equal to the size appends
    CHECK(root["tools"].as_array()->size() == 2);
    CHECK(apply_override(root, "v=[1, 2]") == "v");
    CHECK(root["v"].as_array()->size() == 2);
    CHECK(apply_override(root, "v[0]=5") == "v[0]");
    CHECK(root["v"][0].value<std::int64_t>() == 5);
}

TEST_CASE("the resolved table carries the overrides", "[scenario][overrides]") {
    const fs::path pretend = kSourceDir / "scenarios/tests/inline.toml";
    const std::string text = with(kBase, "fractions = [0.1, 0.9]", "kind = \"file\"\nfile = \"small-bin.toml\"");
    const toml::table t = resolved_scenario_table_from_string(text, pretend, {"run.duration_s=0.125"});
    CHECK(t["run"]["duration_s"].value<double>() == 0.125);
    const fs::path file = t["packing"]["file"].value<std::string>().value_or("");
    CHECK(file.is_absolute());
    CHECK(fs::equivalent(file, kSourceDir / "scenarios/tests/small-bin.toml"));
}

// ------------------------------------------------------------ reader helpers

TEST_CASE("nearest names are suggested within a few edits", "[scenario][reader]") {
    CHECK(levenshtein_distance("kitten", "sitting") == 3);
    CHECK(levenshtein_distance("", "abc") == 3);
    CHECK(levenshtein_distance("dc", "dc") == 0);
    const std::set<std::string> keys{"kn_N_per_m", "kt_N_per_m", "dc", "cohesion_N"};
    CHECK(nearest_name("kn_N_per_mm", keys) == "kn_N_per_m");
    CHECK(nearest_name("cohesion", keys) == "cohesion_N");
    CHECK_FALSE(nearest_name("xy", keys).has_value());  // as far from "dc" as a rewrite
    CHECK_FALSE(nearest_name("friction_deg", keys).has_value());
}

TEST_CASE("found values are described on one line, numbers kept short", "[scenario][reader]") {
    const toml::table t = toml::parse("a = [0.1, 2, \"x\", [true]]\nb = 5e-4\n[c]\nd = 1\n");
    CHECK(describe_node(*t.get("a")) == "array [0.1, 2, \"x\", [true]]");
    CHECK(describe_node(*t.get("b")) == "floating-point 5e-4");
    CHECK(describe_node(*t.get("c")) == "table");
    CHECK(number_text(4.0e-5) == "4e-5");
    CHECK(number_text(1.5e20) == "1.5e+20");
    CHECK(number_text(-0.007) == "-0.007");
}

TEST_CASE("key paths round-trip", "[scenario][reader]") {
    const auto steps = parse_key_path("tools[1].shapes[0].radius_m");
    REQUIRE(steps.size() == 5);
    CHECK(steps[1].is_index());
    CHECK(steps[1].index == 1);
    CHECK(format_key_path(steps) == "tools[1].shapes[0].radius_m");
    CHECK_THROWS_AS(parse_key_path("tools[x]"), std::invalid_argument);
    CHECK_THROWS_AS(parse_key_path("a."), std::invalid_argument);
    CHECK_THROWS_AS(parse_key_path(""), std::invalid_argument);
}

// ------------------------------------------------------------ arc pieces

TEST_CASE("arc pieces are convex, counter-clockwise and cover the bar", "[geometry][arc]") {
    struct Case {
        Vec2 centre_m;
        double radius_m, thickness_m, start_deg, end_deg;
        int segments;
    };
    const Case cases[] = {
        {{-0.40, 0.0}, 0.30, 0.03, 180.0, 270.0, 16},  // the paper's left shank
        {{0.40, 0.0}, 0.30, 0.03, 360.0, 270.0, 16},   // swept clockwise
        {{0.0, 0.0}, 0.08, 0.02, -30.0, 330.0, 48},    // a full ring
        {{0.1, -0.2}, 0.05, 0.099, 10.0, 40.0, 4},     // nearly solid
    };
    for (const Case& c : cases) {
        CAPTURE(c.start_deg, c.end_deg, c.segments);
        const auto pieces = arc_pieces(c.centre_m, c.radius_m, c.thickness_m, c.start_deg, c.end_deg, c.segments);
        REQUIRE(pieces.size() == static_cast<std::size_t>(c.segments));
        double area_m2 = 0.0;
        for (const auto& piece : pieces) {
            REQUIRE(piece.vertices_m.size() == 4);
            CHECK(is_convex_ccw(piece));
            area_m2 += signed_area_m2(piece);
            for (const Vec2 v : piece.vertices_m) {
                const double r = length(v - c.centre_m);
                const bool on_inner = std::abs(r - (c.radius_m - 0.5 * c.thickness_m)) < 1e-12;
                const bool on_outer = std::abs(r - (c.radius_m + 0.5 * c.thickness_m)) < 1e-12;
                CHECK((on_inner || on_outer));
            }
        }
        const double sweep_rad = std::abs(c.end_deg - c.start_deg) * std::numbers::pi / 180.0;
        CHECK(area_m2 == Approx(c.thickness_m * c.radius_m * sweep_rad).epsilon(0.01));
    }
}

TEST_CASE("arc pieces follow the sweep from start to end", "[geometry][arc]") {
    const auto pieces = arc_pieces({-0.40, 0.0}, 0.30, 0.03, 180.0, 270.0, 16);
    // The first piece touches the surface at x = -0.70 +- 0.015; the last one
    // reaches the tip below the centre.
    const auto& first = pieces.front().vertices_m;
    const auto& last = pieces.back().vertices_m;
    CHECK(std::any_of(first.begin(), first.end(),
                      [](Vec2 v) { return std::abs(v.x + 0.715) < 1e-12 && std::abs(v.y) < 1e-12; }));
    CHECK(std::any_of(last.begin(), last.end(),
                      [](Vec2 v) { return std::abs(v.x + 0.40) < 1e-12 && std::abs(v.y + 0.315) < 1e-12; }));
    // Neighbouring pieces share an edge: no gap along the bar.
    for (std::size_t k = 0; k + 1 < pieces.size(); ++k) {
        int shared = 0;
        for (const Vec2 a : pieces[k].vertices_m)
            for (const Vec2 b : pieces[k + 1].vertices_m) shared += length(a - b) < 1e-12 ? 1 : 0;
        CHECK(shared == 2);
    }
}

TEST_CASE("arc_pieces refuses shapes that are not bars", "[geometry][arc]") {
    CHECK_THROWS_AS(arc_pieces({0, 0}, 0.0, 0.01, 0.0, 90.0, 4), std::invalid_argument);
    CHECK_THROWS_AS(arc_pieces({0, 0}, 0.1, 0.2, 0.0, 90.0, 4), std::invalid_argument);
    CHECK_THROWS_AS(arc_pieces({0, 0}, 0.1, 0.01, 0.0, 0.0, 4), std::invalid_argument);
    CHECK_THROWS_AS(arc_pieces({0, 0}, 0.1, 0.01, 0.0, 400.0, 4), std::invalid_argument);
    CHECK_THROWS_AS(arc_pieces({0, 0}, 0.1, 0.01, 0.0, 90.0, 0), std::invalid_argument);
    CHECK_THROWS_AS(arc_pieces({0, 0}, 0.1, 0.01, 0.0, 360.0, 2), std::invalid_argument);  // 180 degrees each
    CHECK_NOTHROW(arc_pieces({0, 0}, 0.1, 0.01, 0.0, 360.0, 3));
}

TEST_CASE("frames are off by default, and their interval must be 0 or at least a step", "[scenario][frames]") {
    CHECK(load_scenario_from_string(kBase, kInline).run.frames_every_s == 0.0);
    const std::string given = with(kBase, "dt_s = 4.0e-5", "dt_s = 4.0e-5\nframes_every_s = 0.0065");
    CHECK(load_scenario_from_string(given, kInline).run.frames_every_s == Approx(0.0065));
    const std::string negative = with(kBase, "dt_s = 4.0e-5", "dt_s = 4.0e-5\nframes_every_s = -0.01");
    message_with(errors_of(negative), {at_line(negative, "frames_every_s"), "run.frames_every_s = -0.01 must be >= 0"});
    const std::string too_fine = with(kBase, "dt_s = 4.0e-5", "dt_s = 4.0e-5\nframes_every_s = 1e-5");
    message_with(errors_of(too_fine), {at_line(too_fine, "frames_every_s"),
                                       "run.frames_every_s = 1e-5 must be 0 (no frames) or at least "
                                       "run.dt_s = 4e-5"});
}
