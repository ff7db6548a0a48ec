#include "parallel/LaunchedRanks.hpp"

#include "core/Error.hpp"

#include <cstdlib>

namespace mps::parallel {

namespace {

/// The positive integer value of an environment variable, 0 if it is unset or not one.
int positive(const char* name)
{
    const char* value = std::getenv(name);
    if (!value || !*value) return 0;
    char* end = nullptr;
    const long n = std::strtol(value, &end, 10);
    return *end == '\0' && n > 0 && n < (1L << 30) ? static_cast<int>(n) : 0;
}

} // namespace

LaunchedRanks launchedRanks()
{
    for (const char* size : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MV2_COMM_WORLD_SIZE"})
        if (const int n = positive(size); n > 1) return {n, size, false};
    // PMIx (Open MPI 5, Slurm with --mpi=pmix) gives this process's rank; rank r > 0 means
    // at least r + 1 ranks
    if (const int rank = positive("PMIX_RANK"); rank > 0) return {rank + 1, "PMIX_RANK", true};
    return {};
}

void checkNotLaunchedOnSeveralRanks(const std::string& application)
{
    const LaunchedRanks launch = launchedRanks();
    if (launch.count <= 1) return;
    const std::string ranks = (launch.atLeast ? "at least " : "") + std::to_string(launch.count);
    const std::string value =
        launch.atLeast ? std::to_string(launch.count - 1) : std::to_string(launch.count);
    throw FatalError(application + " was started by mpirun on " + ranks + " ranks (" +
                     launch.variable + "=" + value + ") without -parallel: each rank would run " +
                     "the whole case and write the same files. Run mpirun -np N " + application +
                     " -parallel (system/decomposeParDict), or " + application +
                     " without mpirun");
}

} // namespace mps::parallel
