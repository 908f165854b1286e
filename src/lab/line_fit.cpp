#include "lab/line_fit.hpp"

#include <cmath>
#include <numbers>

namespace soilbin::lab {

Line fit_line(const std::vector<double>& x, const std::vector<double>& y) {
    Line line;
    line.points = x.size();
    const double n = static_cast<double>(x.size());
    double mx = 0.0, my = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) mx += x[k] / n, my += y[k] / n;
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) {
        sxx += (x[k] - mx) * (x[k] - mx);
        sxy += (x[k] - mx) * (y[k] - my);
        syy += (y[k] - my) * (y[k] - my);
    }
    if (x.size() < 2 || !(sxx > 0.0)) {
        line.slope = line.intercept = NAN;
        return line;
    }
    line.slope = sxy / sxx;
    line.intercept = my - line.slope * mx;
    line.r2 = syy > 0.0 ? sxy * sxy / (sxx * syy) : 1.0;
    return line;
}

MohrCoulomb fit_mohr_coulomb(const std::vector<double>& sigma3_Pa, const std::vector<double>& sigma1_Pa) {
    const Line line = fit_line(sigma3_Pa, sigma1_Pa);
    MohrCoulomb mc;
    mc.r2 = line.r2;
    if (!(line.slope > 0.0)) {  // no envelope: NaN (a slope below 1 gives a negative angle, shown as it is)
        mc.friction_angle_deg = mc.cohesion_Pa = NAN;
        return mc;
    }
    const double root_n = std::sqrt(line.slope);  // tan(45 deg + phi / 2)
    mc.friction_angle_deg = 2.0 * std::atan(root_n) * 180.0 / std::numbers::pi - 90.0;
    mc.cohesion_Pa = line.intercept / (2.0 * root_n);
    return mc;
}

}  // namespace soilbin::lab
