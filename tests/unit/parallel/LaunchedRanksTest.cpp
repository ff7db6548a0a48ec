// The ranks of a launch, read from the variables each launcher sets (no MPI started).

#include "core/Error.hpp"
#include "parallel/LaunchedRanks.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace mps;

namespace {

/// Every launcher variable unset for the test, restored after it.
class LaunchedRanksTest : public ::testing::Test
{
protected:
    static constexpr const char* variables[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE",
                                                "MV2_COMM_WORLD_SIZE", "PMIX_RANK"};
    void SetUp() override
    {
        for (const char* v : variables)
        {
            const char* value = std::getenv(v);
            saved_.emplace_back(value ? value : "", value != nullptr);
            unsetenv(v);
        }
    }
    void TearDown() override
    {
        for (std::size_t k = 0; k < saved_.size(); ++k)
            if (saved_[k].second)
                setenv(variables[k], saved_[k].first.c_str(), 1);
            else
                unsetenv(variables[k]);
    }

private:
    std::vector<std::pair<std::string, bool>> saved_;
};

} // namespace

TEST_F(LaunchedRanksTest, withoutALauncherOneRankAndNoError)
{
    EXPECT_EQ(parallel::launchedRanks().count, 1);
    EXPECT_NO_THROW(parallel::checkNotLaunchedOnSeveralRanks("mpsFoam"));
}

TEST_F(LaunchedRanksTest, oneRankOfALauncherIsNoError)
{
    setenv("OMPI_COMM_WORLD_SIZE", "1", 1);
    setenv("PMIX_RANK", "0", 1);
    EXPECT_EQ(parallel::launchedRanks().count, 1);
    EXPECT_NO_THROW(parallel::checkNotLaunchedOnSeveralRanks("mpsFoam"));
}

TEST_F(LaunchedRanksTest, eachLauncherVariableGivesTheRankCount)
{
    setenv("PMI_SIZE", "4", 1);
    EXPECT_EQ(parallel::launchedRanks().count, 4);
    EXPECT_EQ(parallel::launchedRanks().variable, "PMI_SIZE");
    unsetenv("PMI_SIZE");
    setenv("MV2_COMM_WORLD_SIZE", "3", 1);
    EXPECT_EQ(parallel::launchedRanks().count, 3);
    unsetenv("MV2_COMM_WORLD_SIZE");
    // PMIx gives the rank only: rank 2 means three ranks at least
    setenv("PMIX_RANK", "2", 1);
    EXPECT_EQ(parallel::launchedRanks().count, 3);
    EXPECT_TRUE(parallel::launchedRanks().atLeast);
    // a value that is not a count is not read as one
    setenv("PMIX_RANK", "x", 1);
    EXPECT_EQ(parallel::launchedRanks().count, 1);
}

TEST_F(LaunchedRanksTest, severalRanksAreOneClearError)
{
    setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
    try
    {
        parallel::checkNotLaunchedOnSeveralRanks("mpsFoam");
        FAIL() << "no error";
    }
    catch (const FatalError& error)
    {
        EXPECT_STREQ(error.what(),
                     "mpsFoam was started by mpirun on 2 ranks (OMPI_COMM_WORLD_SIZE=2) without "
                     "-parallel: each rank would run the whole case and write the same files. "
                     "Run mpirun -np N mpsFoam -parallel (system/decomposeParDict), or mpsFoam "
                     "without mpirun");
    }
    unsetenv("OMPI_COMM_WORLD_SIZE");
    setenv("PMIX_RANK", "1", 1);
    EXPECT_THROW(parallel::checkNotLaunchedOnSeveralRanks("mpsFoam"), FatalError);
}
