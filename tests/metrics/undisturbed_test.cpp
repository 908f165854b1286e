// The broken share of the bonds outside every zone.
#include <catch2/catch.hpp>

#include "constructed_bed.hpp"
#include "metrics/failure_metrics.hpp"

using namespace soilbin;
using namespace soilbin::metrics;

TEST_CASE("bonds broken away from every tool count as undisturbed-soil damage", "[metrics][undisturbed]") {
    MetricsInput in = test::lattice_bed();
    in.tools = {test::shank(-0.1), test::shank(0.1)};
    in.tools[1].name = "right";
    // Each shank's zone: the 4 x 10 cells around it. Far from both: every bond in
    // the 2 x 2 cells x in [0, 2) cm, y in [5, 7) cm.
    const int in_zones = test::break_where(
        in, [](Vec2 p) { return p.y > 0.10 && ((p.x > -0.12 && p.x < -0.08) || (p.x > 0.08 && p.x < 0.12)); });
    const int far = test::break_where(in, [](Vec2 p) { return p.x > 0.0 && p.x < 0.02 && p.y > 0.05 && p.y < 0.07; });
    int zone_bonds = 0;
    for (const auto& b : in.bonds) {
        const Vec2 p = test::midpoint(in, b);
        zone_bonds += p.y > 0.10 && ((p.x > -0.12 && p.x < -0.08) || (p.x > 0.08 && p.x < 0.12));
    }
    REQUIRE(zone_bonds == in_zones);
    REQUIRE(far > 0);
    const nlohmann::json m = failure_metrics(in);
    const long outside = static_cast<long>(in.bonds.size()) - zone_bonds;
    CHECK(m["undisturbed_bonds"].get<long>() == outside);
    CHECK(m["undisturbed_broken_fraction"].get<double>() == Approx(static_cast<double>(far) / outside));
    CHECK(m["failure_zones"][0]["area_m2"].get<double>() == Approx(0.004));
    CHECK(m["failure_zones"][1]["area_m2"].get<double>() == Approx(0.004));
}
