// Test runner for the tutorial tests: like gtest_main, but a filter that selects no test is a
// failure (ctest runs this executable once per filter), and a run in which a test was skipped
// (GTEST_SKIP: no mpirun, no ParaView or Xvfb) and none failed exits with 77, which the ctest
// entries (SKIP_RETURN_CODE 77) report as skipped rather than passed.

#include <gtest/gtest.h>

#include <cstdio>

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    const int status = RUN_ALL_TESTS();
    const ::testing::UnitTest& tests = *::testing::UnitTest::GetInstance();
    if (tests.test_to_run_count() == 0)
    {
        std::fprintf(stderr, "no test matches the filter\n");
        return 1;
    }
    if (status == 0 && tests.skipped_test_count() > 0)
    {
        std::fprintf(stderr, "%d of %d tests skipped: exit status 77 (skipped)\n",
                     tests.skipped_test_count(), tests.test_to_run_count());
        return 77;
    }
    return status;
}
