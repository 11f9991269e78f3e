#pragma once
/// The process's place in an MPI run (issue 16). tumbledock runs SPMD: every rank runs the same
/// study, the same control flow; a batch with a codec (engine/batch.h) is spread over the ranks
/// and its results put back on every rank, so each continues with the same numbers. Rank 0 alone
/// writes what the user sees (app/run_command.cpp sends the other ranks' files to a private
/// temporary folder and keeps them quiet).
///
/// MPI starts only when the process was launched by an MPI launcher (mpirun, mpiexec, srun: the
/// launcher's environment names the job's size), so a plain `tumbledock run` never touches MPI and
/// a build without MPI (-DTUMBLEDOCK_MPI=OFF) behaves as a one-rank run.
#include <string>

namespace tumbledock::engine {

struct Ranks {
  int rank = 0;  ///< this process
  int size = 1;  ///< processes in the run
  bool Distributed() const { return size > 1; }
  bool Coordinator() const { return rank == 0; }
};

/// This process's ranks (rank 0 of 1 before RankSession, without MPI or outside a launcher).
const Ranks& WorldRanks();

/// Whether this build has the MPI backend.
bool HaveMpi();

/// Starts MPI for the process's lifetime when it was launched by an MPI launcher; finalises it at
/// destruction. One per process, in main().
class RankSession {
 public:
  RankSession(int* argc, char*** argv);
  ~RankSession();
  RankSession(const RankSession&) = delete;
  RankSession& operator=(const RankSession&) = delete;
};

/// Waits until every rank has come here (MPI_Barrier); nothing without MPI. Every rank must call
/// it at the same point of the control flow.
void SynchroniseRanks();

/// Rank 0's `value` on every rank (MPI_Bcast); `value` itself without MPI. Every rank must call it
/// at the same point of the control flow. For a decision only rank 0 can take (whether it could
/// claim the output folder), so the others stop with it instead of waiting for it in a batch.
bool CoordinatorSays(bool value);

/// Ends every rank of the run at once (MPI_Abort) with `code`; a plain exit without MPI. For an
/// error one rank found that the others would wait for forever.
[[noreturn]] void AbortRun(int code);

}  // namespace tumbledock::engine
