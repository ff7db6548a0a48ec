// Validation: every shipped preset runs every 2-D tutorial, at the tutorial's own spacing, to
// three times the tutorial's end time (a user who wants the flow after it), with no particle
// lost. The original MPS runs on the dam breaks with the collision model, its least addition
// that passes the wall impact (docs/method.md, "The original MPS through the wall impact"):
// without it it diverges inside the tutorials' own end times (Zhou case t = 0.59 s, obstacle
// case t = 0.13 s).

#include "CaseRunner.hpp"
#include "io/Case.hpp"
#include "io/Time.hpp"
#include "io/TimeDirectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;
using namespace mps;

namespace {

/// One tutorial with one preset: the system/mpsModels.<preset> it includes, originalCollision
/// (the original MPS and the collision model) or weaklyCompressible
/// (system/mpsSolution.weaklyCompressible).
struct LongRun
{
    const char* tutorial;
    const char* preset;
};

void selectPreset(const fs::path& caseDir, const std::string& preset)
{
    if (preset == "originalCollision")
        test::selectOriginalWithCollision(caseDir);
    else if (preset == "weaklyCompressible")
        fs::copy_file(caseDir / "system" / "mpsSolution.weaklyCompressible",
                      caseDir / "system" / "mpsSolution", fs::copy_options::overwrite_existing);
    else if (preset != "improved")
        test::selectVariant(caseDir, preset);
}

/// The largest "Courant Number max" of a log.
scalar largestCourantNumber(const std::string& log)
{
    scalar largest = 0;
    const std::string key = "Courant Number max: ";
    for (std::size_t at = log.find(key); at != std::string::npos; at = log.find(key, at + 1))
        largest = std::max(largest, std::stod(log.substr(at + key.size(), 20)));
    return largest;
}

class ValidationLongRun : public ::testing::TestWithParam<LongRun>
{
};

TEST_P(ValidationLongRun, runsToThreeTimesTheTutorialsEndTimeLosingNoParticle)
{
    const LongRun run = GetParam();
    const fs::path caseDir = test::copyTutorial(
        run.tutorial, std::string(run.tutorial) + "-longRun-" + run.preset);
    const fs::path control = caseDir / "system" / "controlDict";
    const scalar endTime = io::Case(caseDir).readDict("system/controlDict").get<scalar>("endTime");
    std::ostringstream longEnd;
    longEnd << 3 * endTime;
    test::setEntry(control, "endTime", longEnd.str());
    test::setEntry(control, "writeInterval", std::to_string(endTime / 4));
    selectPreset(caseDir, run.preset);
    if (HasFatalFailure()) return;
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    const int status = test::runApplication(caseDir, "mpsFoam");
    const std::string log = test::readText(caseDir / "log.mpsFoam");
    const std::string latest = io::Time::listTimes(caseDir).back().name;
    const label fluidAtStart = io::readTimeDirectory(caseDir, "0").count(ParticleType::fluid);
    const label fluidAtEnd = io::readTimeDirectory(caseDir, latest).count(ParticleType::fluid);
    std::cout << run.tutorial << ", " << run.preset << ": to t = " << latest << " of "
              << longEnd.str() << " s, largest Courant number " << largestCourantNumber(log)
              << ", fluid particles " << fluidAtEnd << " of " << fluidAtStart << "\n";
    ASSERT_EQ(status, 0) << log.substr(log.size() - std::min<std::size_t>(log.size(), 2000));
    EXPECT_EQ(latest, longEnd.str());
    EXPECT_EQ(fluidAtEnd, fluidAtStart);
}

INSTANTIATE_TEST_SUITE_P(
    EveryPresetOnEveryTwoDimensionalTutorial, ValidationLongRun,
    ::testing::Values(LongRun{"hydrostatic", "original"}, LongRun{"hydrostatic", "improved"},
                      LongRun{"hydrostatic", "enhanced"}, LongRun{"damBreak", "improved"},
                      LongRun{"damBreak", "enhanced"}, LongRun{"damBreak", "originalCollision"},
                      LongRun{"damBreak", "weaklyCompressible"},
                      LongRun{"damBreakWithObstacle", "improved"},
                      LongRun{"damBreakWithObstacle", "enhanced"},
                      LongRun{"damBreakWithObstacle", "originalCollision"}),
    [](const auto& info) {
        return std::string(info.param.tutorial) + "_" + info.param.preset;
    });

} // namespace
