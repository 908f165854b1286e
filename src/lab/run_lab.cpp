#include "lab/run_lab.hpp"

#include <chrono>

#include "lab/lab_plot.hpp"
#include "lab/lab_tests.hpp"
#include "observers/atomic_file.hpp"
#include "observers/csv_text.hpp"
#include "observers/final_state_csv.hpp"
#include "observers/summary_json.hpp"
#include "observers/wall_clock.hpp"

namespace soilbin::lab {

namespace {

const char* kind_name(LabKind kind) {
    switch (kind) {
        case LabKind::bending: return "bending";
        case LabKind::biaxial: return "biaxial";
        case LabKind::tension: return "tension";
        case LabKind::none: break;
    }
    return "none";
}

std::string curve_csv(const LabCurve& curve) {
    CsvText csv;
    for (const std::string& c : curve.columns) csv.field(c);
    csv.end_row();
    for (const auto& row : curve.rows) {
        for (const double v : row) csv.field(v);
        csv.end_row();
    }
    return csv.str();
}

// The specimen as bonded: its size and what it holds.
nlohmann::json specimen_json(const Specimen& specimen, double thickness_m) {
    const Discs& d = specimen.prepared.world.discs;
    const Box& e = specimen.extent_m;
    double disc_area_m2 = 0.0, mass_kg = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k) {
        disc_area_m2 += 3.141592653589793 * d.r_m[k] * d.r_m[k];
        mass_kg += d.m_kg[k];
    }
    const double area_m2 = (e.hi.x - e.lo.x) * (e.hi.y - e.lo.y);
    return {{"discs", d.size()},
            {"bonds", specimen.prepared.world.bonds.size()},
            {"width_m", e.hi.x - e.lo.x},
            {"height_m", e.hi.y - e.lo.y},
            {"solid_fraction", disc_area_m2 / area_m2},
            {"density_kg_per_m3", mass_kg / (area_m2 * thickness_m)}};
}

}  // namespace

std::vector<double> LabCurve::column(const std::string& name) const {
    std::size_t c = 0;
    while (c < columns.size() && columns[c] != name) ++c;
    if (c == columns.size()) throw std::logic_error("lab curve: no column " + name);
    std::vector<double> values;
    values.reserve(rows.size());
    for (const auto& row : rows) values.push_back(row[c]);
    return values;
}

nlohmann::json run_lab(const Scenario& s, const RunOptions& options, Progress& progress) {
    double settle_wall_time_s = 0.0;
    // The biaxial platens take the mould's place; the beam and the pulled
    // specimen come out of it first.
    const Specimen specimen = specimen_of(s, prepared_bed(s, options, progress, settle_wall_time_s), options.engine,
                                          progress, s.lab.kind != LabKind::biaxial);
    const auto start = std::chrono::steady_clock::now();
    LabResult result;
    switch (s.lab.kind) {
        case LabKind::bending: result = bending_test(s, specimen, options.engine, progress); break;
        case LabKind::biaxial: result = biaxial_test(s, specimen, options.engine, progress); break;
        case LabKind::tension: result = tension_test(s, specimen, options.engine, progress); break;
        case LabKind::none: throw std::logic_error("run_lab: the scenario has no lab test");
    }
    const double wall_time_s = seconds_since(start);
    nlohmann::json lab = result.numbers;
    lab["kind"] = kind_name(s.lab.kind);
    lab["element_thickness_m"] = s.lab.element_thickness_m;
    lab["specimen"] = specimen_json(specimen, s.lab.element_thickness_m);
    const World& initial = specimen.prepared.world;
    const nlohmann::json summary = {
        {"scenario", s.name},
        {"engine", options.engine},
        {"lab", lab},
        {"elements", initial.discs.size()},
        {"bonds_initial", initial.bonds.size()},
        {"dt_s", s.run.dt_s},
        {"steps", result.final_world.step},
        {"wall_time_s", wall_time_s},
        {"threads", options.threads},
        {"packing", packing_json(s, specimen.prepared.report, settle_wall_time_s)},
    };
    const auto& out = options.out_dir;
    std::filesystem::create_directories(out);
    if (!options.resolved_scenario_toml.empty())
        write_file_atomically(out / "scenario.toml", options.resolved_scenario_toml);
    write_file_atomically(out / "particles_initial.csv", particles_csv(initial.discs));
    write_file_atomically(out / "particles_final.csv", particles_csv(result.final_world.discs));
    write_file_atomically(out / "bonds_final.csv", bonds_csv(result.final_world.bonds));
    write_file_atomically(out / "lab_curve.csv", curve_csv(result.curve));
    write_lab_plot(out / "plots", s.lab.kind, result.curve);
    write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
    progress.message(std::string("lab ") + kind_name(s.lab.kind) + ": " + std::to_string(wall_time_s) +
                     " s; results in " + out.string());
    return summary;
}

}  // namespace soilbin::lab
