// A sweep under mpirun (built where MPI is): the ranks' points are the same
// bytes as --jobs points, and the tables the same.
#include <catch2/catch.hpp>

#include <filesystem>

#include "support/run_command.hpp"

using soilbin::testing::read_text;
using soilbin::testing::run_soilbin;
namespace fs = std::filesystem;

TEST_CASE("mpirun -n 2 deals a sweep's points and writes the tables a --jobs sweep writes", "[sweep][mpi]") {
    const fs::path scratch = fs::temp_directory_path() / "soilbin-sweep-mpi-test";
    fs::remove_all(scratch);
    const std::string args =
        "sweep scenarios/tests/small-bin.toml --set run.duration_s=0.01 --set run.frames_every_s=0 "
        "--vary contact.dc=0.003,0.05 --seeds 2 --no-pictures --out ";
    REQUIRE(run_soilbin(args + (scratch / "jobs").string() + " --jobs 2").exit_code == 0);
    // As root too (CI): Open MPI refuses root unless told.
    const std::string mpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n 3 --oversubscribe ";
    const auto r = run_soilbin(args + (scratch / "mpi").string(), mpirun);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("on 2 MPI worker ranks"));
    for (const char* table : {"sweep.csv", "sweep_summary.csv"})
        CHECK(read_text((scratch / "mpi" / table).string()) == read_text((scratch / "jobs" / table).string()));
    const fs::path point = fs::path("points") / "3_contact.dc=0.05_run.seed=2";
    for (const char* file : {"particles_final.csv", "bonds_final.csv", "timeseries.csv", "scenario.toml"})
        CHECK(read_text((scratch / "mpi" / point / file).string()) ==
              read_text((scratch / "jobs" / point / file).string()));
}

TEST_CASE("under mpirun a bad sweep is refused once, by rank 0, with nothing written", "[sweep][mpi]") {
    const fs::path scratch = fs::temp_directory_path() / "soilbin-sweep-mpi-refused";
    fs::remove_all(scratch);
    const std::string mpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n 3 --oversubscribe ";
    const auto r = run_soilbin(
        "sweep scenarios/tests/small-bin.toml --vary contact.no_such_key=1,2 --out " + scratch.string(), mpirun);
    INFO(r.output);
    CHECK(r.exit_code != 0);
    const std::string said = "sweep refused";
    std::size_t times = 0;
    for (auto at = r.output.find(said); at != std::string::npos; at = r.output.find(said, at + said.size())) ++times;
    CHECK(times == 1);
    CHECK(!fs::exists(scratch));
}
