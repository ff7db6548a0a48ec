// paraMPS: the state file it writes for a case names the case's series, colours the fluid by
// p over a sensible range, shows the walls in grey, the surfaces createParticles drew
// (VTK/surfaces) semi-transparent, and sets a 2-D camera; where ParaView and Xvfb are
// installed, ParaView loads it without an error.

#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace mps;
using test::quoted;

namespace {

const fs::path sourceDir = MPS_SOURCE_DIR;

/// Run bin/paraMPS with arguments, logging to log.paraMPS in caseDir.
test::CommandResult paraMPS(const fs::path& caseDir, const std::string& arguments)
{
    return test::runCommand(quoted(sourceDir / "bin" / "paraMPS") + " " + arguments,
                            caseDir / "log.paraMPS");
}

/// The lines of text.
std::vector<std::string> lines(const std::string& text)
{
    std::vector<std::string> result;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) result.push_back(line);
    return result;
}

/// Whether text has the line.
bool hasLine(const std::string& text, const std::string& line)
{
    for (const auto& l : lines(text))
        if (l == line) return true;
    return false;
}

/// The values of the first fact "<proxy type> <property>|v0|v1..." printed by pvsmFacts.py.
std::vector<std::string> factValues(const std::string& facts, const std::string& prefix)
{
    for (const auto& l : lines(facts))
        if (l.starts_with(prefix + "|"))
        {
            std::vector<std::string> values;
            std::istringstream in(l.substr(prefix.size() + 1));
            for (std::string v; std::getline(in, v, '|');) values.push_back(v);
            return values;
        }
    return {};
}

/// The facts of a state file (pvsmFacts.py), its log in the state's directory.
test::CommandResult stateFacts(const fs::path& state)
{
    return test::runCommand("/usr/bin/python3 " +
                                quoted(sourceDir / "tests" / "regression" / "pvsmFacts.py") + " " +
                                quoted(state),
                            state.parent_path() / "log.pvsmFacts");
}

/// The hydrostatic tutorial, coarse, run to 0.2 s: VTK/paraMPS.pvd with 0, 0.1 and 0.2. The
/// CIEMito flume, coarse (as regression.ciemitoFlume), its 0/ as VTK/paraMPS-surfaces.pvd and
/// its structure as createParticles drew it, VTK/surfaces/structure.vtp.
class RegressionParaMPS : public ::testing::Test
{
protected:
    static void SetUpTestSuite()
    {
        caseDir_ = test::coarseHydrostatic("paraMPS", "0.2");
        solved_ = test::runApplication(caseDir_, "createParticles") == 0 &&
                  test::runApplication(caseDir_, "mpsFoam") == 0;
        written_ = paraMPS(caseDir_, "-case " + quoted(caseDir_) + " -stateOnly");
        facts_ = stateFacts(stateFile());

        flume_ = test::copyTutorial("ciemitoFlume", "paraMPS-surfaces");
        test::setEntry(flume_ / "constant" / "particleProperties", "L0", "0.02");
        const fs::path dict = flume_ / "system" / "createParticlesDict";
        test::setEntry(dict, "pistonFace", "1.04");
        test::setEntry(dict, "depth", "0.30");
        test::setEntry(dict, "tankHeight", "0.56");
        flumeCreated_ = test::runApplication(flume_, "createParticles") == 0 &&
                        test::runApplication(flume_, "mpsToVTK") == 0;
        flumeWritten_ = paraMPS(flume_, "-case " + quoted(flume_) + " -stateOnly");
        flumeFacts_ = stateFacts(flumeState());
    }
    static fs::path stateFile() { return caseDir_ / "paraMPS.pvsm"; }
    static fs::path flumeState() { return flume_ / "paraMPS-surfaces.pvsm"; }

    static fs::path caseDir_, flume_;
    static bool solved_, flumeCreated_;
    static test::CommandResult written_, facts_, flumeWritten_, flumeFacts_;
};
fs::path RegressionParaMPS::caseDir_;
fs::path RegressionParaMPS::flume_;
bool RegressionParaMPS::solved_ = false;
bool RegressionParaMPS::flumeCreated_ = false;
test::CommandResult RegressionParaMPS::written_, RegressionParaMPS::facts_;
test::CommandResult RegressionParaMPS::flumeWritten_, RegressionParaMPS::flumeFacts_;

} // namespace

TEST_F(RegressionParaMPS, stateOnlyWritesValidXmlNamingTheCasesSeriesAndP)
{
    ASSERT_TRUE(solved_) << test::readText(caseDir_ / "log.mpsFoam");
    ASSERT_EQ(written_.status, 0) << written_.output;
    EXPECT_NE(written_.output.find("Wrote " + stateFile().string()), std::string::npos);
    ASSERT_EQ(facts_.status, 0) << "not well-formed XML: " << facts_.output;
    const std::string& facts = facts_.output;

    EXPECT_TRUE(hasLine(facts, "version 5.11.0")) << facts;
    EXPECT_TRUE(hasLine(facts, "PVDReader FileName|" + (caseDir_ / "VTK" / "paraMPS.pvd").string()))
        << facts;
    EXPECT_TRUE(hasLine(facts, "GeometryRepresentation ColorArrayName||||0|p")) << facts;
    EXPECT_EQ(facts.find("dangling"), std::string::npos) << facts;
    for (const char* collection :
         {"sources paraMPS.pvd", "sources fluid", "sources walls", "lookup_tables p.PVLookupTable",
          "views RenderView1", "layouts Layout #1"})
        EXPECT_TRUE(hasLine(facts, std::string("registered ") + collection)) << collection;
}

TEST_F(RegressionParaMPS, stateShowsFluidByPressureWallsInGreyFromPlusZAtTheLatestTime)
{
    ASSERT_EQ(facts_.status, 0) << facts_.output;
    const std::string& facts = facts_.output;
    // the thresholds on the particle type: fluid 0, wall 1 and dummy 2
    EXPECT_TRUE(hasLine(facts, "Threshold SelectInputScalars||||0|type"));
    EXPECT_TRUE(hasLine(facts, "Threshold UpperThreshold|0"));
    EXPECT_TRUE(hasLine(facts, "Threshold UpperThreshold|2"));
    EXPECT_TRUE(hasLine(facts, "GeometryRepresentation DiffuseColor|0.6|0.6|0.6"));
    EXPECT_TRUE(hasLine(facts, "GeometryRepresentation Representation|Point Gaussian"));

    // colours from 0 to the initial hydrostatic pressure of the 0.5 m column
    const auto rgb = factValues(facts, "PVLookupTable RGBPoints");
    ASSERT_EQ(rgb.size(), 12u) << facts;
    EXPECT_EQ(std::stod(rgb[0]), 0.0);
    EXPECT_NEAR(std::stod(rgb[8]), 1000 * 9.81 * 0.5, 0.1 * 1000 * 9.81 * 0.5);
    EXPECT_TRUE(hasLine(facts, "PVLookupTable AutomaticRescaleRangeMode|-1"));

    // dimension 2: parallel projection, 2-D interaction, looking down -z at the tank
    EXPECT_TRUE(hasLine(facts, "RenderView CameraParallelProjection|1"));
    EXPECT_TRUE(hasLine(facts, "RenderView InteractionMode|1"));
    const auto position = factValues(facts, "RenderView CameraPosition");
    const auto focus = factValues(facts, "RenderView CameraFocalPoint");
    ASSERT_EQ(position.size(), 3u);
    ASSERT_EQ(focus.size(), 3u);
    EXPECT_EQ(position[0], focus[0]);
    EXPECT_EQ(position[1], focus[1]);
    EXPECT_GT(std::stod(position[2]), std::stod(focus[2]));
    // right of the tank's centre (x = 0.25 m), leaving room for the legend
    EXPECT_GT(std::stod(focus[0]), 0.25);
    EXPECT_LT(std::stod(focus[0]), 0.35);
    EXPECT_TRUE(hasLine(facts, "RenderView OrientationAxesVisibility|0"));
    EXPECT_TRUE(hasLine(facts, "ScalarBarWidgetRepresentation WindowLocation|5"));

    EXPECT_TRUE(hasLine(facts, "TimeKeeper Time|0.2")) << facts;
    EXPECT_TRUE(hasLine(facts, "AnimationScene PlayMode|2")); // snap to the written times
}

TEST_F(RegressionParaMPS, stateShowsTheSurfacesCreateParticlesDrewSemiTransparent)
{
    ASSERT_TRUE(flumeCreated_) << test::readText(flume_ / "log.createParticles");
    ASSERT_EQ(flumeWritten_.status, 0) << flumeWritten_.output;
    EXPECT_NE(flumeWritten_.output.find("; surfaces structure.vtp\n"), std::string::npos)
        << flumeWritten_.output;
    ASSERT_EQ(flumeFacts_.status, 0) << flumeFacts_.output;
    const std::string& facts = flumeFacts_.output;
    // the structure as drawn (moved onto the case's plane and cut), not the STL in its frame
    EXPECT_TRUE(hasLine(facts, "XMLPolyDataReader FileName|" +
                                   (flume_ / "VTK" / "surfaces" / "structure.vtp").string()))
        << facts;
    EXPECT_TRUE(hasLine(facts, "registered sources structure.vtp")) << facts;
    EXPECT_TRUE(hasLine(facts, "GeometryRepresentation Representation|Surface")) << facts;
    EXPECT_TRUE(hasLine(facts, "GeometryRepresentation Opacity|0.4")) << facts;
    EXPECT_TRUE(hasLine(facts, "GeometryRepresentation DiffuseColor|0.85|0.65|0.4")) << facts;
    EXPECT_EQ(facts.find("dangling"), std::string::npos) << facts;
    // shown in the view: fluid, walls, the surface and the colour legend
    EXPECT_EQ(factValues(facts, "RenderView Representations").size(), 4u) << facts;
    // the hydrostatic tank has no surface: none loaded
    EXPECT_EQ(facts_.output.find("XMLPolyDataReader"), std::string::npos) << facts_.output;
    EXPECT_EQ(factValues(facts_.output, "RenderView Representations").size(), 3u);
    EXPECT_EQ(written_.output.find("surface"), std::string::npos) << written_.output;
}

TEST_F(RegressionParaMPS, surfaceFilesNotYetDrawnAreNamedWithWhatToRun)
{
    ASSERT_TRUE(flumeCreated_);
    // the case as one set up before createParticles wrote the surfaces
    const fs::path bare = test::copyTutorial("ciemitoFlume", "paraMPS-undrawn");
    fs::copy(flume_ / "VTK", bare / "VTK", fs::copy_options::recursive);
    fs::rename(bare / "VTK" / "paraMPS-surfaces.pvd", bare / "VTK" / "paraMPS-undrawn.pvd");
    fs::remove_all(bare / "VTK" / "surfaces");
    const auto result = paraMPS(bare, "-case " + quoted(bare) + " -stateOnly");
    ASSERT_EQ(result.status, 0) << result.output;
    EXPECT_NE(result.output.find("\nparaMPS: constant/triSurface holds 1 surface file(s) but "
                                 "VTK/surfaces none: run createParticles to draw them"),
              std::string::npos)
        << result.output;
    EXPECT_EQ(test::readText(bare / "paraMPS-undrawn.pvsm").find("XMLPolyDataReader"),
              std::string::npos);
}

TEST_F(RegressionParaMPS, timeOptionPicksTheNearestWrittenTime)
{
    ASSERT_TRUE(solved_);
    const auto result = paraMPS(caseDir_, "-case " + quoted(caseDir_) + " -stateOnly -time 0.08");
    ASSERT_EQ(result.status, 0) << result.output;
    EXPECT_NE(result.output.find("opening at 0.1;"), std::string::npos) << result.output;
    EXPECT_NE(test::readText(stateFile()).find("<Element index=\"0\" value=\"0.1\" />"),
              std::string::npos);
}

TEST_F(RegressionParaMPS, caseWithoutVTKOrWithABadOptionIsReportedInOneLine)
{
    const fs::path bare = test::copyTutorial("hydrostatic", "paraMPS-noVTK");
    auto result = paraMPS(bare, "-case " + quoted(bare) + " -stateOnly");
    EXPECT_EQ(result.status, 1);
    EXPECT_EQ(result.output, "paraMPS: no VTK/paraMPS-noVTK.pvd in " + bare.string() +
                                 "; run mpsFoam (or mpsToVTK) first\n");
    EXPECT_FALSE(fs::exists(bare / "paraMPS-noVTK.pvsm"));

    result = paraMPS(bare, "-help");
    EXPECT_EQ(result.status, 0);
    EXPECT_TRUE(result.output.starts_with("Usage: paraMPS [-case DIR] [-time T] [-stateOnly]"));
    result = paraMPS(bare, "-cases " + quoted(bare));
    EXPECT_EQ(result.status, 1);
    EXPECT_TRUE(result.output.starts_with("paraMPS: unknown or incomplete option '-cases'\n"));
}

TEST_F(RegressionParaMPS, withoutParaviewOnThePathItWritesTheStateAndSaysHowToInstallIt)
{
    ASSERT_TRUE(solved_);
    const auto result = test::runCommand(
        "PATH=/nonexistent " + quoted(sourceDir / "bin" / "paraMPS") + " -case " + quoted(caseDir_),
        caseDir_ / "log.noParaview");
    EXPECT_EQ(result.status, 1);
    EXPECT_NE(result.output.find("Wrote " + stateFile().string()), std::string::npos);
    EXPECT_NE(result.output.find("paraMPS: paraview not found; install it beside the build with\n"
                                 "    sudo apt-get install --no-install-recommends paraview"),
              std::string::npos)
        << result.output;
}

TEST_F(RegressionParaMPS, paraviewLoadsTheStateWithoutAnError)
{
    if (test::runCommand("command -v paraview && command -v xvfb-run", caseDir_ / "log.which")
            .status != 0)
        GTEST_SKIP() << "paraview or xvfb-run not installed (README: ParaView)";
    ASSERT_EQ(written_.status, 0) << written_.output;
    ASSERT_EQ(flumeWritten_.status, 0) << flumeWritten_.output;
    // an empty test script: ParaView loads the state, plays nothing and exits; the particles
    // alone, and with a surface
    const fs::path script = caseDir_ / "noEvents.xml";
    std::ofstream(script) << "<?xml version=\"1.0\" ?>\n<pqevents>\n</pqevents>\n";
    for (const fs::path& state : {stateFile(), flumeState()})
    {
        const auto result =
            test::runCommand("timeout 300 xvfb-run -a paraview --dr --state=" + quoted(state) +
                                 " --test-script=" + quoted(script) + " --exit",
                             state.parent_path() / "log.paraview");
        EXPECT_EQ(result.status, 0) << state << result.output;
        EXPECT_NE(result.output.find("is finished. Success =  true"), std::string::npos)
            << state << result.output;
        EXPECT_EQ(result.output.find("ERR|"), std::string::npos) << state << result.output;
        EXPECT_EQ(result.output.find("WARN|"), std::string::npos) << state << result.output;
    }
}
