// The paper's three arrangements run end to end (shortened: these are tests;
// the full runs are `make run` and the benchmarks), and the two-curved-shanks
// bed fails where the paper says it does: above the shank tips, while the soil
// away from the tools stays intact (section 3.1).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include <libfccp/csv.h>
#include <nlohmann/json.hpp>

#include "scenario/load_scenario.hpp"
#include "simulation/run_simulation.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {

nlohmann::json run_paper(const std::string& name, const std::vector<std::string>& overrides, const fs::path& out) {
    const Scenario s = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/paper/" + name + ".toml", overrides);
    RunOptions options;
    options.out_dir = out;
    options.show_progress = false;
    return run_simulation(s, options);
}

// Fraction of the bonds whose midpoint (at bonding time) lies in a region that are broken.
struct BondMap {
    std::vector<Vec2> midpoints;
    std::vector<bool> broken;

    explicit BondMap(const fs::path& results) {
        std::vector<Vec2> centres;
        io::CSVReader<2> particles((results / "particles_initial.csv").string());
        particles.read_header(io::ignore_extra_column, "x_m", "y_m");
        double x, y;
        while (particles.read_row(x, y)) centres.push_back({x, y});
        io::CSVReader<3> bonds((results / "bonds_final.csv").string());
        bonds.read_header(io::ignore_extra_column, "i", "j", "state");
        int i, j;
        std::string state;
        while (bonds.read_row(i, j, state)) {
            midpoints.push_back(0.5 * (centres[i] + centres[j]));
            broken.push_back(state == "broken");
        }
    }

    double broken_fraction(const std::function<bool(Vec2)>& inside) const {
        std::size_t total = 0, failed = 0;
        for (std::size_t k = 0; k < midpoints.size(); ++k) {
            if (!inside(midpoints[k])) continue;
            ++total;
            failed += broken[k] ? 1 : 0;
        }
        REQUIRE(total > 200);
        return static_cast<double>(failed) / static_cast<double>(total);
    }
};

}  // namespace

TEST_CASE("two curved shanks crack the bed above their tips and leave the rest intact", "[paper][slow]") {
    // 0.25 s is three vibration cycles, after the scenario's full settling.
    const fs::path out = fs::temp_directory_path() / "soilbin-paper-two-curved-shanks";
    const auto s = run_paper("two-curved-shanks", {"run.duration_s=0.25"}, out);
    // A disordered bed (docs/paper-reconstruction.md): bonds in every direction,
    // about a quarter of them within 7.5 degrees of 0/60/120 (a lattice: 0.92),
    // and less local sixfold order than the lattice's 0.93.
    const auto& fabric = s["fabric"]["initial"];
    CHECK(fabric["fraction_near_lattice"].get<double>() < 0.30);
    CHECK(fabric["mean_abs_psi6"].get<double>() < 0.75);
    // Such a bed of 8 and 7 mm discs jams near a solid fraction of 0.77, so it
    // holds 8-9% fewer elements than the paper's 13,167 (the trade-off measured
    // in docs/paper-reconstruction.md): between 88% and 95% of it.
    CHECK(s["elements"].get<double>() > 0.88 * 13167);
    CHECK(s["elements"].get<double>() < 0.95 * 13167);
    // Table 2's bonds are far weaker in tension (23.6 N at 35 um) than in shear
    // (65.9 N after 0.73 mm of slip): breaks are tensile with few exceptions
    // (docs/physics.md). A shear limit that ignored the cohesion would break
    // thousands in shear.
    const int tensile = s["bonds_broken"]["tensile"].get<int>();
    const int shear = s["bonds_broken"]["shear_compression"].get<int>() + s["bonds_broken"]["shear_tension"].get<int>();
    CHECK(tensile > 500);
    CHECK(shear < 0.05 * tensile);
    for (const auto& tool : s["tools"]) {
        CHECK(tool["peak_force_N"].get<double>() > 100.0);
        CHECK(tool["work_on_soil_J"].get<double>() > 0.0);
    }

    const BondMap map(out);
    // Above each shank: between its tip (|x| = 0.40 m) and where it meets the
    // surface (|x| = 0.70 m), from the working depth up.
    const double above_tips =
        map.broken_fraction([](Vec2 p) { return std::fabs(p.x) > 0.42 && std::fabs(p.x) < 0.68 && p.y > -0.28; });
    // Far from the tools: the middle of the bin, and below the working depth.
    const double middle = map.broken_fraction([](Vec2 p) { return std::fabs(p.x) < 0.15; });
    const double deep = map.broken_fraction([](Vec2 p) { return p.y < -0.34; });
    CHECK(above_tips > 0.15);
    CHECK(middle < 0.03);
    CHECK(deep < 0.03);
}

TEST_CASE("the centre chisel and the three-tool arrangement run end to end", "[paper][slow]") {
    for (const std::string name : {"center-chisel", "curved-shanks-and-chisel"}) {
        const fs::path out = fs::temp_directory_path() / ("soilbin-paper-" + name);
        const auto s = run_paper(name, {"run.duration_s=0.04"}, out);
        CHECK(s["steps"] == 1000);
        CHECK(s["tools"][0]["peak_force_N"].get<double>() > 0.0);
        CHECK(s["bonds_intact"].get<int>() > 0.9 * s["bonds_initial"].get<int>());
        CHECK(fs::exists(out / "bonds_final.csv"));
    }
}

TEST_CASE("the paper's bed at rest: with the shanks held still for 0.3 s no bond breaks", "[paper][slow]") {
    // The bed is bonded where it settled, its velocities zeroed and each bond
    // keeping the friction spring its contact held: it neither cracks nor
    // rings. (Bonds whose springs start from zero take the contacts' load up
    // afresh, and the bed's kinetic energy rises to 0.005-0.03 J.)
    const fs::path out = fs::temp_directory_path() / "soilbin-paper-at-rest";
    const auto s = run_paper(
        "two-curved-shanks",
        {"run.duration_s=0.3", "run.frames_every_s=0", "tools[0].motion.kind=static", "tools[1].motion.kind=static"},
        out);
    CHECK(s["bonds_initial"].get<int>() > 15000);
    CHECK(s["bonds_intact"] == s["bonds_initial"]);
    io::CSVReader<2> series((out / "timeseries.csv").string());
    series.read_header(io::ignore_extra_column, "time_s", "kinetic_energy_J");
    double t_s, ke_J, worst_ke_J = 0.0;
    while (series.read_row(t_s, ke_J))
        if (t_s > 0.01) worst_ke_J = std::max(worst_ke_J, ke_J);
    CHECK(worst_ke_J < 2e-3);  // J, over 12,000 discs: the energy the bed settled with
}
