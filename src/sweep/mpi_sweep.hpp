#pragma once
// A sweep dealt to MPI ranks: `mpirun -n K soilbin sweep ...`. Rank 0 deals
// the points (a rank that finishes asks for the next) and writes the tables;
// ranks 1 to K - 1 run the points, each in its own process as --point would,
// so the points' files are the same bytes as a --jobs run's. Built where
// CMake finds MPI (Debian's libopenmpi-dev): SOILBIN_HAVE_MPI.
#include <cstddef>
#include <cstdlib>

#include "sweep/run_sweep.hpp"

namespace soilbin::sweep {

// Whether this process was started by mpirun (Open MPI, or a PMI launcher).
inline bool launched_by_mpirun() {
    for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
        if (std::getenv(variable)) return true;
    return false;
}

// Whether this process is a rank other than 0 of an mpirun, by the launcher's
// environment: every rank reads the same input and finds the same errors, and
// rank 0 alone reports them.
inline bool is_mpi_worker_rank() {
    for (const char* variable : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
        if (const char* rank = std::getenv(variable)) return std::atoi(rank) > 0;
    return false;
}

#ifdef SOILBIN_HAVE_MPI
// Runs the sweep on every rank of MPI_COMM_WORLD (MPI is initialised and
// finalised here; rank 0 claims the folder, claim_out_dir, and throws its
// refusal); returns the points that failed (on rank 0; 0 elsewhere).
std::size_t run_sweep_mpi(const Plan& plan, const SweepOptions& options, bool& is_rank_0);
#endif

}  // namespace soilbin::sweep
