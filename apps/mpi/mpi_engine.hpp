// The MPI engine of the sweep runner (apps/studies/sweep_study.hpp; built with
// -DWHIP_WITH_MPI, OpenMPI). Rank 0's main thread hands the points out one at
// a time to whichever worker asks (dynamic distribution: a point's cost varies
// tenfold), while rank 0's own worker threads compute points too.
#pragma once
#include <memory>

#include "apps/studies/sweep_study.hpp"

namespace whip::mpi {

// An engine over MPI_COMM_WORLD when this process was started by an MPI
// launcher (mpirun, srun: OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK set);
// otherwise none. MPI is initialised on creation and finalised on destruction.
std::unique_ptr<studies::SweepEngine> launched_engine();

}  // namespace whip::mpi
