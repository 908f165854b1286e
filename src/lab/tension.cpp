// Direct pull. The discs within a grip depth of the specimen's bottom are
// held still and those within it of its top move up at the strain rate
// times the gauge length: prescribed discs, as a test machine's glued caps.
// The load is what the bonds pull the top grip's discs back with; the stress
// is that over the specimen's width times the element thickness a.
#include <algorithm>
#include <cmath>

#include "lab/lab_tests.hpp"
#include "lab/line_fit.hpp"
#include "lab/loading_rig.hpp"
#include "scenario/derived.hpp"

namespace soilbin::lab {

namespace {

// A grip holds the discs whose centres lie within 1.5 largest diameters of
// its end: two layers, so that no disc of the gauge length is held by one bond.
constexpr double kGripDepthDiameters = 1.5;
// The specimen has come apart once the stress falls below this share of its peak.
constexpr double kApartShare = 0.05;
// The modulus: the secant slope from the start to half the peak stress.
constexpr double kModulusTo = 0.5;

}  // namespace

LabResult tension_test(const Scenario& s, const Specimen& specimen, std::string_view engine, Progress& progress) {
    const LabSettings& lab = s.lab;
    const Box& e = specimen.extent_m;
    const Scenario frame = loading_frame(s, e, {});
    World world = loading_world(specimen, frame);
    Discs& d = world.discs;
    const double d_max = *std::max_element(s.packing.diameters_m.begin(), s.packing.diameters_m.end());
    const double grip_m = kGripDepthDiameters * d_max;
    std::vector<std::size_t> top_grip;
    double top_y = 0.0, bottom_y = 0.0;
    std::size_t bottom_count = 0;
    for (std::size_t k = 0; k < d.size(); ++k) {
        const bool in_bottom = d.y_m[k] - e.lo.y < grip_m, in_top = e.hi.y - d.y_m[k] < grip_m;
        if (!in_bottom && !in_top) continue;
        d.prescribed[k] = 1;
        d.vx_m_per_s[k] = d.vy_m_per_s[k] = d.w_rad_per_s[k] = 0.0;
        if (in_top) {
            top_grip.push_back(k);
            top_y += d.y_m[k];
        } else {
            ++bottom_count;
            bottom_y += d.y_m[k];
        }
    }
    if (top_grip.empty() || bottom_count == 0 || top_grip.size() + bottom_count == d.size())
        throw std::runtime_error("lab: the tension specimen is too short for its grips (" +
                                 std::to_string(2.0 * grip_m) + " m of " + std::to_string(e.hi.y - e.lo.y) +
                                 " m): raise lab.specimen_height_m");
    // The gauge length: between the grips' mean centres, where the pull acts.
    const double gauge_m = top_y / static_cast<double>(top_grip.size()) - bottom_y / static_cast<double>(bottom_count);
    const double speed = lab.strain_rate_per_s * gauge_m;
    for (const std::size_t k : top_grip) d.vy_m_per_s[k] = speed;
    LoadingRig rig(frame, std::move(world), engine);

    LabResult result;
    result.curve.columns = {"time_s", "strain", "stress_Pa", "bonds_broken"};
    const double duration_s = lab.max_strain / lab.strain_rate_per_s,
                 area_m2 = (e.hi.x - e.lo.x) * lab.element_thickness_m;
    const std::int64_t steps = std::llround(duration_s / s.run.dt_s), every = steps_per_sample(s);
    double load_sum_N = 0.0, peak_Pa = 0.0;
    std::int64_t in_sum = 0;
    for (std::int64_t k = 1; k <= steps; ++k) {
        rig.step();
        const Discs& now = rig.world().discs;
        for (const std::size_t g : top_grip) load_sum_N -= now.fy_N[g];
        ++in_sum;
        if (k % every == 0 || k == steps) {
            const double stress_Pa = load_sum_N / static_cast<double>(in_sum) / area_m2;
            result.curve.rows.push_back({rig.world().time_s, speed * rig.world().time_s / gauge_m, stress_Pa,
                                         static_cast<double>(rig.world().bonds.broken_total())});
            load_sum_N = 0.0;
            in_sum = 0;
            peak_Pa = std::max(peak_Pa, stress_Pa);
            // Apart: bonds have broken and the load has fallen away (the grips'
            // start, a dashpot's jolt, is no peak to measure from).
            if (rig.world().bonds.broken_total() > 0 && stress_Pa < kApartShare * peak_Pa) break;
        }
        progress.update("tension", rig.world().time_s, duration_s, k, rig.world());
    }
    const std::vector<double> strain = result.curve.column("strain"), stress = result.curve.column("stress_Pa");
    const std::size_t peak_at =
        static_cast<std::size_t>(std::max_element(stress.begin(), stress.end()) - stress.begin());
    std::size_t half_at = 0;
    while (half_at < peak_at && stress[half_at] < kModulusTo * stress[peak_at]) ++half_at;
    result.numbers = {{"tensile_strength_Pa", stress[peak_at]},
                      {"strain_at_peak", strain[peak_at]},
                      {"modulus_Pa", strain[half_at] > 0.0 ? stress[half_at] / strain[half_at] : NAN},
                      {"gauge_length_m", gauge_m},
                      {"bonds_broken", rig.world().bonds.broken_total()}};
    result.final_world = rig.world();
    return result;
}

}  // namespace soilbin::lab
