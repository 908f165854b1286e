// Biaxial compression, one test per confining pressure, on fresh copies of
// one specimen. Four frictionless platens: the bottom one fixed, the side
// ones servo-controlled to hold the confining pressure (as PFC's biaxial
// test holds it; a membrane of bonded discs would add a stiffness of its
// own and bonds to calibrate), the top one servo-controlled too while the
// specimen is consolidated, then driven down at the axial strain rate.
// Stresses are forces over the platen's contact length times the element
// thickness a (section 2.5); compression positive.
#include <algorithm>
#include <cmath>

#include "lab/lab_tests.hpp"
#include "lab/line_fit.hpp"
#include "lab/loading_rig.hpp"
#include "scenario/derived.hpp"

namespace soilbin::lab {

namespace {

enum Platens : std::size_t { bottom, top, left, right };
// Consolidation ends once every platen's stress has stayed within this share
// of the confining pressure for kSteadyFor_s, or after kMaxConsolidation_s.
constexpr double kSteadyShare = 0.02, kSteadyFor_s = 0.02, kMaxConsolidation_s = 0.5;
constexpr double kFollow_s = 0.01;
constexpr double kModulusFrom = 0.1, kModulusTo = 0.5;

// The specimen's size between the platens at their current offsets.
struct Size {
    double width_m, height_m;
};

class Biaxial {
public:
    Biaxial(const Scenario& s, const Specimen& specimen, std::string_view engine)
        : s_(s), e_(specimen.extent_m), rig_(frame(s, specimen), loading_world(specimen, frame(s, specimen)), engine) {
        const double d_min = *std::min_element(s.packing.diameters_m.begin(), s.packing.diameters_m.end());
        // The discs against a platen act as springs in parallel, one per disc along it.
        wall_stiffness_N_per_m_ = s.contact.kn_N_per_m * std::max(1.0, (e_.hi.y - e_.lo.y) / d_min);
        platen_stiffness_N_per_m_ = s.contact.kn_N_per_m * std::max(1.0, (e_.hi.x - e_.lo.x) / d_min);
    }

    Size size() const {
        return {e_.hi.x + rig_.offset_m(right).x - e_.lo.x - rig_.offset_m(left).x,
                e_.hi.y + rig_.offset_m(top).y - e_.lo.y - rig_.offset_m(bottom).y};
    }
    double axial_stress_Pa() const {
        return 0.5 * (rig_.mean_force_N(top).y - rig_.mean_force_N(bottom).y) / (size().width_m * a());
    }
    double lateral_stress_Pa() const {
        return 0.5 * (rig_.mean_force_N(right).x - rig_.mean_force_N(left).x) / (size().height_m * a());
    }

    // One step with the side walls (and, while consolidating, the top platen)
    // steered towards the confining pressure by this step's loads.
    void step(double confining_Pa, bool consolidating, double max_speed_m_per_s) {
        const World& w = rig_.world();
        const Size now = size();
        const double dt = rig_.dt_s();
        const double side_target_N = confining_Pa * now.height_m * a();
        const double right_speed = steady_[right] + servo_speed_m_per_s(w.tools[right].force_N.x, side_target_N,
                                                                        wall_stiffness_N_per_m_, dt, max_speed_m_per_s);
        const double left_speed = steady_[left] + servo_speed_m_per_s(-w.tools[left].force_N.x, side_target_N,
                                                                      wall_stiffness_N_per_m_, dt, max_speed_m_per_s);
        rig_.steer(right, {right_speed, 0.0});
        rig_.steer(left, {-left_speed, 0.0});
        follow(right, right_speed);
        follow(left, left_speed);
        if (consolidating) {
            const double top_speed =
                steady_[top] + servo_speed_m_per_s(w.tools[top].force_N.y, confining_Pa * now.width_m * a(),
                                                   platen_stiffness_N_per_m_, dt, max_speed_m_per_s);
            rig_.steer(top, {0.0, top_speed});
            follow(top, top_speed);
        }
        rig_.step();
    }

    LoadingRig& rig() { return rig_; }

    // A wall that must keep moving (the specimen bulging out as it is
    // sheared) would need a steady load error to keep a proportional servo
    // going: each wall's speed, followed over kFollow_s, is fed forward so that the error can fall to zero.
    void follow(std::size_t platen, double speed) {
        steady_[platen] += (rig_.dt_s() / kFollow_s) * (speed - steady_[platen]);
    }
    const Box& extent() const { return e_; }

private:
    static Scenario frame(const Scenario& s, const Specimen& specimen) {
        const Box& e = specimen.extent_m;
        const double w = e.hi.x - e.lo.x, h = e.hi.y - e.lo.y, t = 0.25 * std::max(w, h);
        // The platens reach past each other's faces, so that no disc finds a gap at a corner.
        std::vector<ToolSettings> platens{
            platen("bottom-platen", Box{{e.lo.x - w, e.lo.y - t}, {e.hi.x + w, e.lo.y}}, 0.0),
            platen("top-platen", Box{{e.lo.x - w, e.hi.y}, {e.hi.x + w, e.hi.y + t}}, 0.0),
            platen("left-wall", Box{{e.lo.x - t, e.lo.y - h}, {e.lo.x, e.hi.y + h}}, 0.0),
            platen("right-wall", Box{{e.hi.x, e.lo.y - h}, {e.hi.x + t, e.hi.y + h}}, 0.0),
        };
        const Box reach{{e.lo.x - w - t, e.lo.y - h - t}, {e.hi.x + w + t, e.hi.y + h + t}};
        return loading_frame(s, reach, std::move(platens));
    }
    double a() const { return s_.lab.element_thickness_m; }

    const Scenario& s_;
    Box e_;
    LoadingRig rig_;
    double wall_stiffness_N_per_m_ = 0.0, platen_stiffness_N_per_m_ = 0.0;
    double steady_[4] = {0.0, 0.0, 0.0, 0.0};  // each platen's followed speed, m/s (outward positive for the walls)
};

}  // namespace

LabResult biaxial_test(const Scenario& s, const Specimen& specimen, std::string_view engine, Progress& progress) {
    const LabSettings& lab = s.lab;
    LabResult result;
    result.curve.columns = {"confining_Pa", "time_s",    "axial_strain", "volumetric_strain",
                            "sigma1_Pa",    "sigma3_Pa", "deviator_Pa",  "bonds_broken"};
    nlohmann::json tests = nlohmann::json::array();
    std::vector<double> peak_sigma3, peak_sigma1;
    const std::int64_t every = steps_per_sample(s);
    for (const double confining_Pa : lab.confining_pressures_Pa) {
        Biaxial test(s, specimen, engine);
        LoadingRig& rig = test.rig();
        const double h0 = specimen.extent_m.hi.y - specimen.extent_m.lo.y;
        const double axial_speed = lab.strain_rate_per_s * h0;
        // Consolidation: all three servo-controlled, at most ten times the axial speed.
        const double consolidation_speed = 10.0 * axial_speed;
        const std::int64_t max_steps = std::llround(kMaxConsolidation_s / s.run.dt_s);
        const std::int64_t steady_steps = std::llround(kSteadyFor_s / s.run.dt_s);
        std::int64_t steady = 0, k = 0;
        for (; k < max_steps && steady < steady_steps; ++k) {
            test.step(confining_Pa, true, consolidation_speed);
            rig.reset_means();  // one step's loads: the stresses below are this step's
            const bool ok = std::fabs(test.axial_stress_Pa() - confining_Pa) < kSteadyShare * confining_Pa &&
                            std::fabs(test.lateral_stress_Pa() - confining_Pa) < kSteadyShare * confining_Pa;
            steady = ok ? steady + 1 : 0;
            progress.update("biaxial consolidation", k * s.run.dt_s, kMaxConsolidation_s, k, rig.world());
        }
        if (steady < steady_steps)
            progress.warning("biaxial test at " + std::to_string(confining_Pa) +
                             " Pa: the consolidation did not hold the pressure within 2 % for " +
                             std::to_string(kSteadyFor_s) + " s in " + std::to_string(kMaxConsolidation_s) + " s");
        const double consolidation_s = k * s.run.dt_s;

        // Shear: the top platen down at the strain rate, the walls holding the pressure.
        const Size start = test.size();
        const std::size_t bonds_before = rig.world().bonds.broken_total();
        rig.steer(top, {0.0, -lab.strain_rate_per_s * start.height_m});
        const double duration_s = lab.max_strain / lab.strain_rate_per_s;
        const std::int64_t steps = std::llround(duration_s / s.run.dt_s);
        rig.reset_means();
        const double t0 = rig.world().time_s;
        const std::size_t first_row = result.curve.rows.size();
        double peak_q = -INFINITY, peak_s1 = NAN, peak_s3 = NAN, peak_strain = NAN, sum_s3 = 0.0;
        std::size_t samples = 0;
        for (std::int64_t j = 1; j <= steps; ++j) {
            test.step(confining_Pa, false, consolidation_speed);
            if (j % every == 0 || j == steps) {
                const Size now = test.size();
                const double strain = 1.0 - now.height_m / start.height_m;
                const double volumetric = 1.0 - now.height_m * now.width_m / (start.height_m * start.width_m);
                const double s1 = test.axial_stress_Pa(), s3 = test.lateral_stress_Pa();
                result.curve.rows.push_back({confining_Pa, rig.world().time_s - t0, strain, volumetric, s1, s3, s1 - s3,
                                             static_cast<double>(rig.world().bonds.broken_total() - bonds_before)});
                sum_s3 += s3;
                ++samples;
                if (s1 - s3 > peak_q) {
                    peak_q = s1 - s3;
                    peak_s1 = s1;
                    peak_s3 = s3;
                    peak_strain = strain;
                }
                rig.reset_means();
            }
            progress.update("biaxial", (rig.world().time_s - t0), duration_s, j, rig.world());
        }
        peak_sigma3.push_back(peak_s3);
        peak_sigma1.push_back(peak_s1);
        // The modulus: the deviator's slope against the axial strain over its
        // linear part, up to half the peak (the seating of the platens on the
        // specimen's rough top is over by a tenth of it).
        std::vector<double> fit_strain, fit_deviator;
        for (std::size_t row = first_row; row < result.curve.rows.size(); ++row) {
            const double q = result.curve.rows[row][6], strain = result.curve.rows[row][2];
            if (strain > peak_strain) break;
            if (q >= kModulusFrom * peak_q && q <= kModulusTo * peak_q) {
                fit_strain.push_back(strain);
                fit_deviator.push_back(q);
            }
        }
        const Line modulus = fit_line(fit_strain, fit_deviator);
        tests.push_back({{"confining_Pa", confining_Pa},
                         {"consolidation_s", consolidation_s},
                         {"peak_deviator_Pa", peak_q},
                         {"sigma1_at_peak_Pa", peak_s1},
                         {"sigma3_at_peak_Pa", peak_s3},
                         {"sigma3_mean_Pa", sum_s3 / static_cast<double>(std::max<std::size_t>(1, samples))},
                         {"axial_strain_at_peak", peak_strain},
                         {"modulus_Pa", modulus.slope},
                         {"bonds_broken", rig.world().bonds.broken_total() - bonds_before}});
        result.final_world = rig.world();
    }
    const MohrCoulomb mc = fit_mohr_coulomb(peak_sigma3, peak_sigma1);
    result.numbers = {{"tests", tests},
                      {"friction_angle_deg", mc.friction_angle_deg},
                      {"cohesion_Pa", mc.cohesion_Pa},
                      {"mohr_coulomb_fit_r2", mc.r2}};
    return result;
}

}  // namespace soilbin::lab
