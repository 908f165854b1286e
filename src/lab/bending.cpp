// Three-point bending (section 2.5's test on a 15 x 5 x 5 cm prism of soil).
// The beam rests on two narrow supports span_m apart; a flat loader comes
// down on its middle at loading_velocity_m_per_s. Its load against its
// travel is the beam's curve; the stiffness is the slope of its linear part.
#include <algorithm>
#include <cmath>

#include "lab/lab_tests.hpp"
#include "lab/line_fit.hpp"
#include "lab/loading_rig.hpp"
#include "scenario/derived.hpp"

namespace soilbin::lab {

namespace {

constexpr double kSupportWidth_m = 0.01, kLoaderWidth_m = 0.012, kBlockHeight_m = 0.02;
// The linear part: from a tenth of the peak load (past the seating of the
// loader on the beam's rough top) to half of it (before bonds start to fail).
constexpr double kLinearFrom = 0.1, kLinearTo = 0.5;
enum Platens : std::size_t { left_support, right_support, loader };

}  // namespace

LabResult bending_test(const Scenario& s, const Specimen& specimen, std::string_view engine, Progress& progress) {
    const LabSettings& lab = s.lab;
    const Discs& d = specimen.prepared.world.discs;
    const Box& e = specimen.extent_m;
    std::vector<ToolSettings> platens;
    for (const double side : {-1.0, 1.0}) {
        const double x = 0.5 * side * lab.span_m, lo = x - 0.5 * kSupportWidth_m, hi = x + 0.5 * kSupportWidth_m;
        const double top = face_height_m(d, lo, hi, true);
        platens.push_back(platen(side < 0 ? "left-support" : "right-support",
                                 Box{{lo, top - kBlockHeight_m}, {hi, top}}, s.contact.friction_deg));
    }
    const double half = 0.5 * kLoaderWidth_m, bottom = face_height_m(d, -half, half, false);
    platens.push_back(platen("loader", Box{{-half, bottom}, {half, bottom + kBlockHeight_m}}, s.contact.friction_deg));
    const Box reach{{e.lo.x, e.lo.y - kBlockHeight_m}, {e.hi.x, e.hi.y + kBlockHeight_m}};
    const Scenario frame = loading_frame(s, reach, std::move(platens));
    LoadingRig rig(frame, loading_world(specimen, frame), engine);
    rig.steer(loader, {0.0, -lab.loading_velocity_m_per_s});

    LabResult result;
    result.curve.columns = {"time_s", "deflection_m", "load_N", "left_support_N", "right_support_N", "bonds_broken"};
    const double duration_s = lab.max_deflection_m / lab.loading_velocity_m_per_s;
    const std::int64_t steps = std::llround(duration_s / s.run.dt_s), every = steps_per_sample(s);
    double crack_deflection_m = NAN, crack_load_N = NAN, last_load_N = 0.0;
    for (std::int64_t k = 1; k <= steps; ++k) {
        rig.step();
        const double deflection_m = -rig.offset_m(loader).y;
        if (std::isnan(crack_deflection_m) && rig.world().bonds.broken_total() > 0) {
            crack_deflection_m = deflection_m;
            crack_load_N = last_load_N;
        }
        if (k % every == 0 || k == steps) {
            last_load_N = rig.mean_force_N(loader).y;
            result.curve.rows.push_back({rig.world().time_s, deflection_m, last_load_N,
                                         -rig.mean_force_N(left_support).y, -rig.mean_force_N(right_support).y,
                                         static_cast<double>(rig.world().bonds.broken_total())});
            rig.reset_means();
        }
        progress.update("bending", rig.world().time_s, duration_s, k, rig.world());
    }

    const std::vector<double> deflection = result.curve.column("deflection_m"), load = result.curve.column("load_N");
    const auto peak = std::max_element(load.begin(), load.end());
    const std::size_t peak_at = static_cast<std::size_t>(peak - load.begin());
    std::vector<double> fit_x, fit_y;
    for (std::size_t k = 0; k <= peak_at; ++k)
        if (load[k] >= kLinearFrom * *peak && load[k] <= kLinearTo * *peak) {
            fit_x.push_back(deflection[k]);
            fit_y.push_back(load[k]);
        }
    const Line line = fit_line(fit_x, fit_y);
    result.numbers = {
        {"stiffness_N_per_m", line.slope},
        {"stiffness_fit_r2", line.r2},
        {"stiffness_fit_points", line.points},
        // Stiffness scales with the thickness out of the plane: the model's
        // beam is a elements thick, the measured prism prism_thickness_m.
        {"stiffness_at_prism_thickness_N_per_m", line.slope * lab.prism_thickness_m / lab.element_thickness_m},
        {"peak_load_N", *peak},
        {"deflection_at_peak_m", deflection[peak_at]},
        {"deflection_at_first_crack_m", crack_deflection_m},
        {"load_at_first_crack_N", crack_load_N},
        {"span_m", lab.span_m},
    };
    result.final_world = rig.world();
    return result;
}

}  // namespace soilbin::lab
