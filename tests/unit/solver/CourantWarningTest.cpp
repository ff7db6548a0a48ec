// The Courant warning of a fixed time step: when it is printed and what it says.

#include "io/Case.hpp"
#include "io/Time.hpp"
#include "solver/CourantWarning.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace mps;

namespace {

io::Case makeCase(const std::string& name, const std::string& adjustTimeStep)
{
    const auto root = fs::path(MPS_TEST_TMP) / "courantWarning" / name;
    fs::remove_all(root);
    fs::create_directories(root / "system");
    fs::create_directories(root / "0");
    std::ofstream(root / "system" / "controlDict")
        << "startFrom startTime;\nstartTime 0;\nendTime 1;\ndeltaT 0.0005;\n"
        << "writeControl timeStep;\nwriteInterval 100;\nadjustTimeStep " << adjustTimeStep
        << ";\nmaxCo 0.1;\nmaxDeltaT 0.0005;\n";
    return io::Case(root);
}

/// How many warnings a sequence of Courant numbers gives, one per step.
int warnings(const io::Case& c, const std::vector<scalar>& courant, std::string* text = nullptr)
{
    io::Time time(c);
    solver::CourantWarning warning;
    std::ostringstream os;
    for (const scalar co : courant)
    {
        time.advance();
        warning.check(os, time, co);
    }
    if (text) *text = os.str();
    int count = 0;
    for (std::size_t at = os.str().find("WARNING"); at != std::string::npos;
         at = os.str().find("WARNING", at + 1))
        ++count;
    return count;
}

} // namespace

TEST(CourantWarning, fixedStepWarnsWhenTheCourantNumberPassesMaxCoAndAtEachNewHeight)
{
    const io::Case c = makeCase("fixed", "no");
    EXPECT_EQ(warnings(c, {0.05, 0.1, 0.09}), 0) << "at or below maxCo";
    std::string text;
    EXPECT_EQ(warnings(c, {0.05, 0.12, 0.12, 0.15}, &text), 1);
    EXPECT_NE(text.find("--> WARNING: Courant number 0.12 at time 0.001 is above maxCo 0.1 "
                        "(eq. 12) with the fixed deltaT 0.0005 s"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("adjustTimeStep yes; in system/controlDict"), std::string::npos) << text;
    // each warning after the first waits for 1.5 times the last: 0.12, 0.19, 0.3, 0.88
    EXPECT_EQ(warnings(c, {0.12, 0.17, 0.19, 0.2, 0.28, 0.3, 0.4, 0.88, 0.5}), 4);
}

TEST(CourantWarning, adjustableStepNeverWarns)
{
    // the step follows maxCo; a Courant number above it lasts one step at most
    EXPECT_EQ(warnings(makeCase("adjustable", "yes"), {0.05, 0.3, 0.88}), 0);
}
