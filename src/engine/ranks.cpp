#include "engine/ranks.h"

#include <cstdlib>

#ifdef TUMBLEDOCK_HAVE_MPI
#include <mpi.h>
#endif

namespace tumbledock::engine {
namespace {

Ranks& MutableRanks() {
  static Ranks ranks;
  return ranks;
}

#ifdef TUMBLEDOCK_HAVE_MPI
bool started = false;

/// Launchers name the job's size in the environment: Open MPI's mpirun, PMIx (Open MPI 4, Slurm
/// srun --mpi=pmix), PMI-1/2 (MPICH, srun --mpi=pmi2).
bool LaunchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}
#endif

}  // namespace

const Ranks& WorldRanks() { return MutableRanks(); }

bool HaveMpi() {
#ifdef TUMBLEDOCK_HAVE_MPI
  return true;
#else
  return false;
#endif
}

RankSession::RankSession(int* argc, char*** argv) {
#ifdef TUMBLEDOCK_HAVE_MPI
  if (!LaunchedByMpi()) return;
  // Only the thread that calls RunBatch talks to MPI; the engine's OpenMP threads never do.
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &MutableRanks().rank);
  MPI_Comm_size(MPI_COMM_WORLD, &MutableRanks().size);
#else
  (void)argc;
  (void)argv;
#endif
}

RankSession::~RankSession() {
#ifdef TUMBLEDOCK_HAVE_MPI
  if (started) MPI_Finalize();
#endif
}

void SynchroniseRanks() {
#ifdef TUMBLEDOCK_HAVE_MPI
  if (started && MutableRanks().Distributed()) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

bool CoordinatorSays(bool value) {
#ifdef TUMBLEDOCK_HAVE_MPI
  if (started && MutableRanks().Distributed()) {
    int flag = value ? 1 : 0;
    MPI_Bcast(&flag, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return flag != 0;
  }
#endif
  return value;
}

void AbortRun(int code) {
#ifdef TUMBLEDOCK_HAVE_MPI
  if (started && MutableRanks().Distributed()) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

}  // namespace tumbledock::engine
