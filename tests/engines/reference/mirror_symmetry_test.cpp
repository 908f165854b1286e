// The paper's two shanks are mirror images, so any difference between their
// ensembles comes from the beds, provided the kernel and the metrics are
// symmetric themselves: a bed that is its own mirror image, under the
// paper's shanks, must stay its own mirror image and give the two shanks the
// same metrics.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "engines/common/close_pairs.hpp"
#include "engines/reference/reference_engine.hpp"
#include "metrics/failure_metrics.hpp"
#include "metrics/metrics_input.hpp"
#include "packing/packing.hpp"
#include "scenario/load_scenario.hpp"

using namespace soilbin;

TEST_CASE("a mirror-symmetric bed under the paper's two shanks stays symmetric, and so do its metrics",
          "[reference][symmetry][slow]") {
    const Scenario s = load_scenario(std::string(SOILBIN_SOURCE_DIR) + "/scenarios/paper/two-curved-shanks.toml");
    // Rows of 7 mm discs 2 um closer than touching, each row symmetric about x = 0.
    World w;
    const double r = 0.0035, spacing = 2 * r - 2e-6, row_height = spacing * std::sqrt(3.0) / 2;
    for (int row = 0; - s.bin.depth_m + r + row * row_height < -r; ++row) {
        const int n = row % 2 == 0 ? 228 : 227;
        for (int k = 0; k < n; ++k)
            w.discs.add({(k - (n - 1) / 2.0) * spacing, -s.bin.depth_m + r + row * row_height}, r, 0.023, 1);
    }
    w.tools = tools_at_start(s);
    remove_discs_in_tools(w.discs, w.tools);
    const std::size_t n = w.discs.size();
    std::map<std::pair<long, long>, std::size_t> at;
    const auto key = [](double x, double y) { return std::pair(std::lround(x * 1e7), std::lround(y * 1e7)); };
    for (std::size_t k = 0; k < n; ++k) at[key(w.discs.x_m[k], w.discs.y_m[k])] = k;
    std::vector<std::size_t> mirror(n);
    for (std::size_t k = 0; k < n; ++k) {
        const auto it = at.find(key(-w.discs.x_m[k], w.discs.y_m[k]));
        REQUIRE(it != at.end());
        mirror[k] = it->second;
    }
    REQUIRE(install_bonds(w, {}) > 40000);
    reference::ReferenceEngine engine(s, std::move(w));
    const pictures::DiscPositions initial = metrics::disc_positions(engine.world().discs);
    for (int step = 0; step < 1000; ++step) engine.step();  // 40 ms: the first upstroke, 1,600 bonds broken
    const World& end = engine.world();
    REQUIRE(end.bonds.broken_total() > 1000);
    double worst_m = 0.0, worst_rad_per_s = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        worst_m = std::max({worst_m, std::fabs(end.discs.x_m[k] + end.discs.x_m[mirror[k]]),
                            std::fabs(end.discs.y_m[k] - end.discs.y_m[mirror[k]])});
        worst_rad_per_s =
            std::max(worst_rad_per_s, std::fabs(end.discs.w_rad_per_s[k] + end.discs.w_rad_per_s[mirror[k]]));
    }
    CHECK(worst_m < 1e-10);  // rounding only: the discs are summed in another order on each side
    CHECK(worst_rad_per_s < 1e-5);
    CHECK(end.tools[0].work_on_soil_J == Approx(end.tools[1].work_on_soil_J).epsilon(1e-9));
    const nlohmann::json m = metrics::failure_metrics(metrics::metrics_input(s, initial, end));
    const auto& planes = m["failure_plane_angle_deg"];
    CHECK(planes[0]["outer_side"] == "right");
    CHECK(planes[1]["outer_side"] == "left");
    CHECK(planes[0]["enclosing_deg"].get<double>() == Approx(planes[1]["enclosing_deg"].get<double>()).epsilon(1e-9));
    CHECK(planes[0]["angle_deg"].get<double>() == Approx(planes[1]["angle_deg"].get<double>()).epsilon(1e-9));
    CHECK(m["failure_zones"][0]["area_m2"] == m["failure_zones"][1]["area_m2"]);
}
