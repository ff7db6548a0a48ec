#pragma once
// How many ranks a launcher (mpirun, mpiexec, srun) started this process among, read from the
// environment it sets, without starting MPI: for a run that was launched on several ranks
// but not asked to run decomposed (mpsFoam without -parallel), which would otherwise run the
// whole case once per rank, every copy writing the same files.

#include <string>

namespace mps::parallel {

/// The number of ranks of the launch and the variable that says so.
struct LaunchedRanks
{
    int count = 1;        ///< 1: not launched by an MPI launcher (or on one rank)
    std::string variable; ///< e.g. "OMPI_COMM_WORLD_SIZE"; empty when count is 1
    /// Whether count is a lower bound only (PMIx gives this rank's number, not the size).
    bool atLeast = false;
};

/// Open MPI's OMPI_COMM_WORLD_SIZE, MPICH's and Intel MPI's PMI_SIZE, MVAPICH's
/// MV2_COMM_WORLD_SIZE; failing those, a PMIx launch's PMIX_RANK r > 0 says r + 1 at least.
LaunchedRanks launchedRanks();

/// A FatalError if the program was launched on more than one rank: "<application> was started
/// by mpirun on N ranks (OMPI_COMM_WORLD_SIZE=N) without -parallel ...".
void checkNotLaunchedOnSeveralRanks(const std::string& application);

} // namespace mps::parallel
