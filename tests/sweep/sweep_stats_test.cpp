// A sweep's numbers: which scalars of a summary become columns, and their
// statistics over seeds against values worked by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <sstream>

#include "sweep/sweep_stats.hpp"
#include "sweep/sweep_tables.hpp"

using namespace soilbin::sweep;

TEST_CASE("a summary's scalars are named by their path, lists of tools by the tool", "[sweep]") {
    const auto summary = nlohmann::json::parse(R"({
        "elements": 12, "settled": true, "engine": "reference",
        "bonds_broken": {"tensile": 3, "shear_tension": 1},
        "tools": [{"name": "left", "work_on_soil_J": 2.5}, {"name": "right", "work_on_soil_J": 4.0}],
        "metrics": {"zones": [{"tool": "left", "area_m2": 0.04, "outline_m": [[0, 1], [1, 1]]}]},
        "profile": [1, 2, 3]})");
    using Scalars = std::vector<std::pair<std::string, double>>;
    CHECK(summary_scalars(summary) == Scalars{{"bonds_broken.shear_tension", 1.0},
                                              {"bonds_broken.tensile", 3.0},
                                              {"elements", 12.0},
                                              {"metrics.zones.left.area_m2", 0.04},
                                              {"settled", 1.0},
                                              {"tools.left.work_on_soil_J", 2.5},
                                              {"tools.right.work_on_soil_J", 4.0}});
}

TEST_CASE("the statistics of a column: sample sd and Student's 95% interval of the mean", "[sweep]") {
    // 2 4 4 4 5 5 7 9: mean 5, squares 32, sd sqrt(32 / 7) = 2.13809; t(0.975, 7) = 2.3646,
    // half-width 2.3646 * 2.13809 / sqrt(8) = 1.78748.
    const ColumnStats s = column_stats({2, 4, 4, 4, 5, 5, 7, 9});
    CHECK(s.n == 8);
    CHECK(s.mean == Approx(5.0));
    CHECK(s.sd == Approx(2.13809).epsilon(1e-5));
    CHECK(s.min == 2.0);
    CHECK(s.max == 9.0);
    CHECK(s.ci95_low == Approx(5.0 - 1.78748).epsilon(1e-5));
    CHECK(s.ci95_high == Approx(5.0 + 1.78748).epsilon(1e-5));
    const ColumnStats one = column_stats({3.0});
    CHECK(one.mean == 3.0);
    CHECK(std::isnan(one.sd));
    CHECK(std::isnan(one.ci95_low));
    CHECK(std::isnan(column_stats({}).mean));
}

TEST_CASE("Student's t at 0.975 from the table, between its rows, and towards the normal", "[sweep]") {
    CHECK(student_t_975(1) == Approx(12.7062));
    CHECK(student_t_975(7) == Approx(2.3646));
    CHECK(student_t_975(30) == Approx(2.0423));
    CHECK(student_t_975(50) == Approx(2.0086).epsilon(5e-4));   // tables: 2.0086
    CHECK(student_t_975(200) == Approx(1.9719).epsilon(5e-4));  // tables: 1.9719
    CHECK(student_t_975(1000000000) == Approx(1.95996).epsilon(1e-5));
}

namespace {
// A plan of two grid points x three seeds over small-bin (the tables need no runs).
Plan two_by_three() {
    PlanRequest r;
    r.scenario = std::string(SOILBIN_SOURCE_DIR) + "/scenarios/tests/small-bin.toml";
    r.vary = {"contact.dc=0.003,0.01"};
    r.seeds = 3;
    r.seeds_given = true;
    return make_plan(r);
}
}  // namespace

TEST_CASE("the sweep's tables: a row per run, and per grid point the statistics over its seeds", "[sweep]") {
    const Plan plan = two_by_three();
    std::vector<std::optional<nlohmann::json>> summaries(6);
    const double tensile[6] = {10, 14, 12, 100, 0, 0};
    for (int k = 0; k < 4; ++k)  // points 4 and 5 not run yet
        summaries[k] = nlohmann::json{{"bonds_broken", {{"tensile", tensile[k]}}}, {"wall_time_s", 1.0 + k}};
    const SweepTables t = sweep_tables(plan, summaries, "soilbin sweep ...");
    CHECK(t.points_done == 4);
    // Runs: 4 rows; the wall time measures the machine and is left out.
    CHECK(t.runs_csv ==
          "point,grid_point,contact.dc,run.seed,bonds_broken.tensile\n"
          "0_contact.dc=0.003_run.seed=1,0,0.003,1,10\n"
          "1_contact.dc=0.003_run.seed=2,0,0.003,2,14\n"
          "2_contact.dc=0.003_run.seed=3,0,0.003,3,12\n"
          "3_contact.dc=0.01_run.seed=1,1,0.01,1,100\n");
    // 10 12 14: mean 12, sd 2, half-width t(0.975, 2) 2 / sqrt(3) = 4.3027 * 1.1547005 = 4.96833001.
    std::istringstream rows(t.summary_csv);
    std::string header, first, second;
    std::getline(rows, header);
    std::getline(rows, first);
    std::getline(rows, second);
    CHECK(header ==
          "grid_point,contact.dc,runs,bonds_broken.tensile.n,bonds_broken.tensile.mean,bonds_broken.tensile.sd,"
          "bonds_broken.tensile.min,bonds_broken.tensile.max,bonds_broken.tensile.ci95_low,"
          "bonds_broken.tensile.ci95_high");
    CHECK(first == "0,0.003,3,3,12,2,10,14,7.031669994,16.96833001");
    CHECK(second == "1,0.01,1,1,100,,100,100,,");  // one seed: no spread
    const auto& stats = t.json["grid_points"][0]["stats"]["bonds_broken.tensile"];
    CHECK(stats["sd"].get<double>() == Approx(2.0));
    CHECK(t.json["grid_points"][1]["stats"]["bonds_broken.tensile"]["sd"].is_null());
    CHECK(t.json["command"] == "soilbin sweep ...");
}
