// Where a sweep runs: one process, or the ranks of an MPI job (built with
// OpenMPI; active only when started by mpirun). Ranks share work through the
// case store on a shared file system; rank 0 gathers and writes the calibration.
#pragma once

namespace regoseis::calibrate {

struct RankInfo {
  int rank = 0, ranks = 1;
  bool mpi = false;
};

/// Starts MPI when the process runs under mpirun (and the build has MPI).
RankInfo start_ranks();
/// Waits for every rank (no-op without MPI).
void wait_for_all_ranks();
void finish_ranks();

}  // namespace regoseis::calibrate
