// Test runner for the tutorial tests: like gtest_main, but a filter that selects no test is a
// failure (ctest runs this executable once per filter).

#include <gtest/gtest.h>

#include <cstdio>

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    const int status = RUN_ALL_TESTS();
    if (::testing::UnitTest::GetInstance()->test_to_run_count() == 0)
    {
        std::fprintf(stderr, "no test matches the filter\n");
        return 1;
    }
    return status;
}
