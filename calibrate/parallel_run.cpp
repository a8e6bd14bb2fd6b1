#include "calibrate/parallel_run.hpp"

#include <cstdlib>

#ifdef REGOSEIS_HAVE_MPI
#include <mpi.h>
#endif

namespace regoseis::calibrate {

namespace {
bool under_mpirun() {
  // OpenMPI's launcher sets these; a plain run does not start MPI at all (no
  // singleton start-up, no warnings on machines without a network).
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}
}  // namespace

RankInfo start_ranks() {
  RankInfo r;
#ifdef REGOSEIS_HAVE_MPI
  if (under_mpirun()) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &r.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &r.ranks);
    r.mpi = true;
  }
#endif
  return r;
}

void wait_for_all_ranks() {
#ifdef REGOSEIS_HAVE_MPI
  int started = 0;
  MPI_Initialized(&started);
  if (started) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void finish_ranks() {
#ifdef REGOSEIS_HAVE_MPI
  int started = 0, finished = 0;
  MPI_Initialized(&started);
  MPI_Finalized(&finished);
  if (started && !finished) MPI_Finalize();
#endif
}

}  // namespace regoseis::calibrate
