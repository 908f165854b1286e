#include "packing/strip_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace soilbin {

double strip_width_m(const Discs& discs) {
    const double largest_r_m = discs.size() ? *std::max_element(discs.r_m.begin(), discs.r_m.end()) : 0.005;
    // 2.4 cm for the paper's discs; 1.6 and 2.4 cm ran alike, 4 cm a little slower on two threads.
    return 3.0 * 2.0 * largest_r_m;
}

void order_in_strips(Discs& discs, double strip_width_m) {
    const std::size_t n = discs.size();
    if (n == 0) return;
    const double left_m = *std::min_element(discs.x_m.begin(), discs.x_m.end());
    std::vector<long> strip(n);
    for (std::size_t k = 0; k < n; ++k) strip[k] = std::lround(std::floor((discs.x_m[k] - left_m) / strip_width_m));
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (strip[a] != strip[b]) return strip[a] < strip[b];
        return discs.y_m[a] < discs.y_m[b];
    });
    discs.reorder(order);
}

}  // namespace soilbin
