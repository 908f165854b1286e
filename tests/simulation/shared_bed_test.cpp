// A shared bed: which keys it depends on, and a bed read back is the bed
// that was saved, bit for bit.
#include <catch2/catch.hpp>

#include <filesystem>

#include "scenario/load_scenario.hpp"
#include "simulation/shared_bed.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {
const fs::path small_bin = fs::path(SOILBIN_SOURCE_DIR) / "scenarios/tests/small-bin.toml";
}

TEST_CASE("runs that differ only after bonding share a bed key, the others do not", "[packing][sweep]") {
    const std::string base = bed_key(small_bin, {});
    CHECK(base.size() == 16);
    for (const char* after : {"contact.dc=0.05", "contact.cohesion_N=30", "contact.kt_N_per_m=5e5",
                              "run.duration_s=0.05", "run.frames_every_s=0.01", "name=\"other\""})
        CHECK(bed_key(small_bin, {std::string(after)}) == base);
    for (const char* before :
         {"run.seed=2", "contact.friction_deg=30", "contact.kn_N_per_m=8e5", "contact.joints=linear", "run.dt_s=2e-5",
          "packing.settle_s=0.3", "tools[0].friction_deg=20", "bin.width_m=0.31"})
        CHECK(bed_key(small_bin, {std::string(before)}) != base);
}

TEST_CASE("a shared bed reads back bit for bit, and refuses another scenario's key", "[packing][sweep]") {
    const Scenario s = load_scenario(small_bin);
    PreparedPacking saved;
    Discs& d = saved.world.discs;
    for (int k = 0; k < 5; ++k) d.add({0.01 * k, -0.05 + 1e-7 * k}, 0.0035, 0.023, 1);
    d.vx_m_per_s[2] = 1.0 / 3.0;
    d.fx_N[4] = -2.5;
    saved.world.bonds.install(0, 1, 0.125);
    saved.world.bonds.install(1, 2, -3.0e-3);
    saved.report.settle_steps = 1234;
    saved.report.ke_per_disc_at_bonding_J = 1.0 / 7.0;
    saved.report.bonds_installed = 2;
    saved.world.touching_pairs = 2;
    const fs::path file = fs::temp_directory_path() / "soilbin-shared-bed-test" / "bed.bed";
    fs::remove_all(file.parent_path());
    write_shared_bed(file, "abc", saved, 4.5);

    const SharedBed bed = read_shared_bed(file, "abc", s);
    const Discs& r = bed.prepared.world.discs;
    REQUIRE(r.size() == 5);
    CHECK(r.x_m == d.x_m);
    CHECK(r.y_m == d.y_m);
    CHECK(r.vx_m_per_s == d.vx_m_per_s);
    CHECK(r.fx_N == d.fx_N);
    CHECK(r.type == d.type);
    REQUIRE(bed.prepared.world.bonds.size() == 2);
    CHECK(bed.prepared.world.bonds.second(1) == 2);
    CHECK(bed.prepared.world.bonds.shear_spring_N(0) == 0.125);
    CHECK(bed.prepared.world.bonds.shear_spring_N(1) == -3.0e-3);
    CHECK(bed.prepared.report.settle_steps == 1234);
    CHECK(bed.prepared.report.ke_per_disc_at_bonding_J == 1.0 / 7.0);
    CHECK(bed.prepared.world.touching_pairs == 2);
    CHECK(bed.prepared.world.tools.size() == s.tools.size());  // made afresh from the run's scenario
    CHECK(bed.settle_wall_time_s == 4.5);
    CHECK_THROWS_WITH(read_shared_bed(file, "abd", s), Catch::Contains("a bed of another scenario"));
}
