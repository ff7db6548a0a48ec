// The 3-D cases (issue 17), from tutorials/damBreak3D (its models, the enhanced preset with the
// Tsukamoto2016 detector).
//   Regression (coarse, seconds): a 3-D tank at rest holds rho g h within 5 %, with the
//   semi-implicit and with the weakly compressible scheme; a coarse 3-D
//   dam break with the box loses no particle and its front reaches the box when it did (0.444 s,
//   within 0.03 s); a stopped and restarted 3-D run reproduces the uninterrupted one bit for bit.
//   Validation (the tutorial's default spacing, 6 s): the criteria against the
//   experiment of Kleefsman et al. 2005 (experiment/kleefsman_2005_spheric2_exp.csv).

#include "CaseRunner.hpp"
#include "io/Time.hpp"
#include "io/TimeDirectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;
using namespace mps;

namespace {

constexpr scalar g = 9.81, rho = 1000;

/// The damBreak3D tutorial copied as name with its regions and controlDict replaced: a tank
/// (x, y) = 0.2 x 0.2 m holding water depth m deep at L0, at rest; a probe probeHeight above
/// the floor at the centre; fixed steps of dt up to endTime, written every writeInterval.
fs::path tankAtRest(const std::string& name, const std::string& L0, scalar depth,
                    const std::string& endTime, const std::string& writeInterval,
                    const std::string& dt, scalar probeHeight = 0.05)
{
    const fs::path caseDir = test::copyTutorial("damBreak3D", name);
    test::setEntry(caseDir / "constant" / "particleProperties", "L0", L0);
    // the tutorial's domain (up to 2 m, from -0.15 m) holds this tank too
    std::ofstream(caseDir / "system" / "createParticlesDict")
        << "FoamFile { version 2.0; format ascii; class dictionary; object createParticlesDict; }\n"
        << "regions\n{\n"
        << "    water { type fluidBox; min (0 0 0); max (0.2 0.2 " << depth
        << "); hydrostaticPressure yes; }\n"
        << "    tank { type tank; min (0 0 0); max (0.2 0.2 " << depth + 0.1
        << "); openTop yes; wallLayers 1; dummyLayers 2; }\n}\n";
    std::ofstream(caseDir / "system" / "controlDict")
        << "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
        << "application mpsFoam;\nstartFrom latestTime;\nstartTime 0;\nstopAt endTime;\n"
        << "endTime " << endTime << ";\ndeltaT " << dt << ";\nwriteControl adjustableRunTime;\n"
        << "writeInterval " << writeInterval << ";\npurgeWrite 0;\nwriteFormat binary;\n"
        << "writePrecision 17;\ntimeFormat general;\ntimePrecision 6;\nadjustTimeStep no;\n"
        << "maxCo 0.2;\nmaxDeltaT " << dt << ";\n"
        << "functions\n{\n"
        << "    probes { type probes; fields (p); probeLocations ((0.1 0.1 " << probeHeight
        << ")); }\n}\n";
    return caseDir;
}

/// Fluid and inactive particle counts of a time directory.
std::pair<label, label> counts(const fs::path& caseDir, const std::string& time)
{
    const ParticleSet p = io::readTimeDirectory(caseDir, time);
    return {p.count(ParticleType::fluid), p.count(ParticleType::inactive)};
}

/// A tank of tankAtRest run to 1 s, held at rest: fluidParticles fluid particles at 0 and 1 s
/// and none lost; the probe's mean over 0.5-1 s within 5 % of rho g h, h = probeDepth below
/// the initial surface; at 1 s the fluid's RMS speed below 5 % of sqrt(g depth), the 2-D
/// tests' bound (the largest speed printed: the enhanced preset stirs its surface layer).
void expectTankAtRest(const fs::path& caseDir, label fluidParticles, scalar depth,
                      scalar probeDepth, const std::string& what)
{
    const auto [fluid0, inactive0] = counts(caseDir, "0");
    const auto [fluid, inactive] = counts(caseDir, "1");
    EXPECT_EQ(fluid0, fluidParticles);
    EXPECT_EQ(fluid, fluid0);
    EXPECT_EQ(inactive, 0);
    const test::ProbeSeries probe =
        test::readProbes(caseDir / "postProcessing" / "probes" / "0" / "p");
    ASSERT_FALSE(probe.time.empty());
    EXPECT_NEAR(probe.time.back(), 1.0, 1e-9);
    const auto [mean, deviation] = probe.statistics(0, 0.5);
    const scalar rhoGh = rho * g * probeDepth;
    std::cout << what << ": p/(rho g h) over 0.5-1 s, mean " << mean / rhoGh
              << ", standard deviation " << deviation / rhoGh << "\n";
    EXPECT_NEAR(mean / rhoGh, 1.0, 0.05);
    const ParticleSet last = io::readTimeDirectory(caseDir, "1");
    scalar vMax = 0, sum2 = 0;
    for (std::size_t i = 0; i < last.size(); ++i)
        if (last.isFluid(i))
        {
            vMax = std::max(vMax, last.velocity[i].norm());
            sum2 += last.velocity[i].squaredNorm();
        }
    const scalar waveSpeed = std::sqrt(g * depth);
    const scalar rms = std::sqrt(sum2 / static_cast<scalar>(fluid));
    std::cout << "    at t = 1 s: RMS speed " << rms / waveSpeed << ", largest "
              << vMax / waveSpeed << " of sqrt(g h)\n";
    EXPECT_LT(rms, 0.05 * waveSpeed);
}


} // namespace

TEST(RegressionHydrostatic3D, aTankAtRestHoldsRhoGhWithinFivePercent)
{
    // 10 x 10 x 15 fluid particles (L0 = 0.02 m, 0.3 m deep), 1 s; the probe 0.25 m deep
    const fs::path caseDir = tankAtRest("hydrostatic3D", "0.02", 0.3, "1", "0.5", "0.002");
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    ASSERT_EQ(test::runApplication(caseDir, "mpsFoam", "", "OMP_NUM_THREADS=1"), 0)
        << test::readText(caseDir / "log.mpsFoam");
    expectTankAtRest(caseDir, 1500, 0.3, 0.25, "3-D tank at rest");
}

TEST(RegressionWeaklyCompressible3D, aTankAtRestHoldsRhoGhAtTheFloorWithinFivePercent)
{
    // pressureScheme weaklyCompressible (docs/method.md) in the 3-D tank: 8 x 8 x 8 fluid
    // particles (L0 = 0.025 m, 0.2 m deep), c0 = 15 m/s (10 sqrt(g depth) = 14), 6 substeps
    // of 3.3e-4 s per step of 0.002 s, 1 s; the settings of
    // tutorials/damBreak/system/mpsSolution.weaklyCompressible otherwise. The probe on the
    // lowest fluid layer (z = L0/2, 0.1875 m below the initial surface)
    const scalar depth = 0.2, probeHeight = 0.0125;
    const fs::path caseDir =
        tankAtRest("weaklyCompressible3D", "0.025", depth, "1", "0.5", "0.002", probeHeight);
    std::ofstream(caseDir / "system" / "mpsSolution")
        << "FoamFile { version 2.0; format ascii; class dictionary; object mpsSolution; }\n"
        << "pressureScheme\n{\n    model weaklyCompressible;\n"
        << "    weaklyCompressibleCoeffs { soundSpeed 15; }\n}\n"
        << "pressure { solver CHOLMOD; }\n"
        << "freeSurface { model numberDensity; numberDensityCoeffs { beta 0.97; } }\n"
        << "wallPressure { model Adami2012; }\n"
        << "shifting { model Lind2012; Lind2012Coeffs { coefficient 0.01; maxShift 0.1; } }\n"
        << "collision { model none; }\nwallRepulsion { model none; }\nreorderInterval 10;\n";
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    ASSERT_EQ(test::runApplication(caseDir, "mpsFoam", "", "OMP_NUM_THREADS=1"), 0)
        << test::readText(caseDir / "log.mpsFoam");
    const std::string log = test::readText(caseDir / "log.mpsFoam");
    EXPECT_NE(log.find("Selecting pressure scheme weaklyCompressible"), std::string::npos);
    EXPECT_NE(log.find("in 6 substeps"), std::string::npos);
    expectTankAtRest(caseDir, 512, depth, depth - probeHeight,
                     "3-D tank at rest, weaklyCompressible, the floor probe");
}

TEST(RegressionRestart3D, stoppedAndRestartedRunReproducesTheUninterruptedOneBitForBit)
{
    const fs::path straight = tankAtRest("restart3D-straight", "0.025", 0.2, "0.2", "0.1", "0.002");
    test::expectRestartReproduces(
        straight, tankAtRest("restart3D-restarted", "0.025", 0.2, "0.2", "0.1", "0.002"), "0.1",
        "0.2");
    EXPECT_GT(io::readTimeDirectory(straight, "0.2").count(ParticleType::fluid), 500);
}

TEST(RegressionDamBreak3D, coarseRunLosesNoParticleAndItsFrontReachesTheBoxWhenMeasured)
{
    // L0 = 0.05 m (25 x 20 x 11 fluid particles), the tank's walls cut to 0.6 m; run to 0.6 s,
    // beyond the arrival, so that a late front is told from one that never arrives
    const fs::path caseDir = test::coarseDamBreak3D("damBreak3D-coarse", "0.6", "0.3");
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    ASSERT_EQ(test::runApplication(caseDir, "mpsFoam", "", "OMP_NUM_THREADS=1"), 0)
        << "see " << caseDir / "log.mpsFoam";
    const auto [fluid0, inactive0] = counts(caseDir, "0");
    const auto [fluid, inactive] = counts(caseDir, "0.6");
    EXPECT_EQ(fluid0, 25 * 20 * 11);
    EXPECT_EQ(fluid, fluid0) << "no particle lost";
    EXPECT_EQ(inactive, 0);
    // the front (smallest x near the floor) from the water's edge at 1.97 m to the box's face
    // at 0.8245 m: the experiment's P1 rises at 0.39 s (Kleefsman et al. 2005)
    const test::ProbeSeries front =
        test::readProbes(caseDir / "postProcessing" / "surgeFront" / "0" / "surgeFront.dat");
    ASSERT_FALSE(front.time.empty());
    EXPECT_NEAR(front.values.front()[0], 1.97 + 0.025, 1e-9) << "at first the water's edge";
    EXPECT_NEAR(front.time.back(), 0.6, 1e-9) << "the front recorded to the end";
    scalar arrival = -1;
    for (std::size_t k = 0; k < front.time.size(); ++k)
        if (front.values[k][0] <= 0.8245 + 0.05)
        {
            arrival = front.time[k];
            break;
        }
    std::cout << "3-D dam break, L0 = 0.05 m: the front at the box at t = " << arrival
              << " s (the experiment's P1 rise: 0.39 s)\n";
    ASSERT_GT(arrival, 0) << "the front never reached the box in 0.6 s; last at x = "
                          << front.values.back()[0] << " m";
    // measured 0.444 s; within 0.03 s (7 %) of it
    EXPECT_NEAR(arrival, 0.444, 0.03);
}

TEST(RegressionDamBreak3D, theBoxReadFromItsStlFileGivesTheSolidBoxRunByteForByte)
{
    // tutorials/damBreak3D's ./Allrun stlBox, coarse: the box region replaced by the
    // surfaceSolid of constant/triSurface/box.stl; 0/ and the run to 0.1 s byte-identical
    const fs::path solidBox = test::coarseDamBreak3D("damBreak3D-solidBox", "0.1", "0.1");
    const fs::path stlBox = test::coarseDamBreak3D("damBreak3D-stlBox", "0.1", "0.1");
    const fs::path dict = stlBox / "system" / "createParticlesDict";
    std::string text = test::readText(dict);
    const std::size_t begin = text.find("    box\n"), end = text.find("    }\n", begin);
    ASSERT_NE(begin, std::string::npos);
    text.replace(begin, end + 6 - begin,
                 "    box { type surfaceSolid; file box.stl; wallLayers 1; }\n");
    std::ofstream(dict) << text;
    for (const fs::path& caseDir : {solidBox, stlBox})
    {
        ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
        ASSERT_EQ(test::runApplication(caseDir, "mpsFoam", "", "OMP_NUM_THREADS=1"), 0)
            << "see " << caseDir / "log.mpsFoam";
    }
    EXPECT_NE(test::readText(stlBox / "log.createParticles").find("region box (surfaceSolid): 0 fluid, 66 wall, 6 dummy"),
              std::string::npos);
    for (const char* time : {"0", "0.1"})
        for (const auto& field : fs::recursive_directory_iterator(solidBox / time))
        {
            if (!field.is_regular_file()) continue;
            const fs::path name = fs::relative(field.path(), solidBox / time);
            EXPECT_EQ(test::readText(field.path()), test::readText(stlBox / time / name))
                << time << "/" << name.string() << " differs";
        }
}

namespace {

/// Centred moving average of width seconds (the 10 ms), as tutorials/damBreak3D/plot.py.
std::vector<scalar> movingAverage(const std::vector<scalar>& t, const std::vector<scalar>& v,
                                  scalar width = 0.01)
{
    std::vector<scalar> out(v.size());
    std::size_t lo = 0, hi = 0;
    scalar total = 0;
    for (std::size_t k = 0; k < v.size(); ++k)
    {
        while (hi < v.size() && t[hi] <= t[k] + width / 2) total += v[hi++];
        while (t[lo] < t[k] - width / 2) total -= v[lo++];
        out[k] = total / static_cast<scalar>(hi - lo);
    }
    return out;
}

/// The first time the 10-ms average of v exceeds threshold (-1 if never).
scalar firstRise(const std::vector<scalar>& t, const std::vector<scalar>& v, scalar threshold)
{
    const std::vector<scalar> average = movingAverage(t, v);
    for (std::size_t k = 0; k < t.size(); ++k)
        if (average[k] > threshold) return t[k];
    return -1;
}

/// The mean of v over lo <= t <= hi.
scalar windowMean(const std::vector<scalar>& t, const std::vector<scalar>& v, scalar lo, scalar hi)
{
    scalar sum = 0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
        if (t[k] >= lo && t[k] <= hi)
        {
            sum += v[k];
            ++count;
        }
    return count > 0 ? sum / static_cast<scalar>(count) : 0;
}

/// The RMS of v - reference over the simulation's times up to hi, the reference interpolated.
scalar rmsDifference(const std::vector<scalar>& t, const std::vector<scalar>& v,
                     const std::vector<scalar>& tRef, const std::vector<scalar>& ref, scalar hi)
{
    scalar sum2 = 0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
        if (t[k] <= hi)
        {
            const scalar d = v[k] - test::interpolate(tRef, ref, t[k]);
            sum2 += d * d;
            ++count;
        }
    return count > 0 ? std::sqrt(sum2 / static_cast<scalar>(count)) : 1e9;
}

/// Column k of a table of rows.
std::vector<scalar> column(const std::vector<std::vector<scalar>>& rows, std::size_t k)
{
    std::vector<scalar> c;
    for (const auto& row : rows) c.push_back(row.at(k));
    return c;
}

/// The tutorial as shipped (L0 = 0.55/20 m, 6 s), run once, with the experiment.
class ValidationDamBreak3D : public ::testing::Test
{
protected:
    static void SetUpTestSuite()
    {
        caseDir_ = test::copyTutorial("damBreak3D", "damBreak3D-validation");
        createStatus_ = test::runApplication(caseDir_, "createParticles");
        solverStatus_ = test::runApplication(caseDir_, "mpsFoam");
        // t, P1..P8, H3, H2, H1, H4 (the CSV's column-order note)
        const auto rows = test::readCsv(fs::path(MPS_SOURCE_DIR) / "tutorials" / "damBreak3D" /
                                        "experiment" / "kleefsman_2005_spheric2_exp.csv");
        tExp_ = column(rows, 0);
        p1Exp_ = column(rows, 1);
        h2Exp_ = column(rows, 10);
        h4Exp_ = column(rows, 12);
    }
    void SetUp() override
    {
        ASSERT_EQ(createStatus_, 0) << test::readText(caseDir_ / "log.createParticles");
        ASSERT_EQ(solverStatus_, 0) << "see " << caseDir_ / "log.mpsFoam";
    }
    static test::ProbeSeries read(const std::string& name, const std::string& file)
    {
        return test::readProbes(caseDir_ / "postProcessing" / name / "0" / file);
    }
    static inline fs::path caseDir_;
    static inline int createStatus_ = -1, solverStatus_ = -1;
    static inline std::vector<scalar> tExp_, p1Exp_, h2Exp_, h4Exp_;
};

} // namespace

TEST_F(ValidationDamBreak3D, runsSixSecondsAndLosesNoParticle)
{
    const std::string last = io::Time::listTimes(caseDir_).back().name;
    EXPECT_NEAR(std::stod(last), 6.0, 1e-6);
    const auto [fluid0, inactive0] = counts(caseDir_, "0");
    const auto [fluid, inactive] = counts(caseDir_, last);
    std::cout << "damBreak3D: " << fluid0 << " fluid particles, " << inactive
              << " left the domain by t = " << last << " s\n";
    EXPECT_EQ(inactive, 0);
}

TEST_F(ValidationDamBreak3D, firstRiseAtP1WithinThirtyMillisecondsOfTheExperiment)
{
    const test::ProbeSeries sensors = read("boxFront", "p");
    const scalar riseExp = firstRise(tExp_, p1Exp_, 1000);
    const scalar rise = firstRise(sensors.time, column(sensors.values, 0), 1000);
    std::cout << "P1 first rise (10 ms average above 1 kPa): " << rise << " s, experiment "
              << riseExp << " s\n";
    EXPECT_NEAR(riseExp, 0.39, 0.01) << "the experiment's own";
    EXPECT_NEAR(rise, riseExp, 0.03);
}

TEST_F(ValidationDamBreak3D, meanP1OverPointSixToOnePointTwoSecondsWithinTwentyFivePercent)
{
    const test::ProbeSeries sensors = read("boxFront", "p");
    const scalar meanExp = windowMean(tExp_, p1Exp_, 0.6, 1.2);
    const scalar mean = windowMean(sensors.time, column(sensors.values, 0), 0.6, 1.2);
    std::cout << "P1 mean over 0.6-1.2 s: " << mean << " Pa, experiment " << meanExp << " Pa ("
              << 100 * (mean / meanExp - 1) << " %)\n";
    EXPECT_NEAR(meanExp, 3400, 200) << "the experiment's own";
    EXPECT_NEAR(mean / meanExp, 1.0, 0.25);
}

TEST_F(ValidationDamBreak3D, waterHeightsH4AndH2FollowTheExperiment)
{
    const test::ProbeSeries h = read("waterHeight", "waterHeight.dat");
    const scalar rmsH4 = rmsDifference(h.time, column(h.values, 3), tExp_, h4Exp_, 6.0);
    const scalar rmsH2 = rmsDifference(h.time, column(h.values, 1), tExp_, h2Exp_, 6.0);
    std::cout << "water heights, RMS difference over 0-6 s: H4 " << rmsH4 << " m, H2 " << rmsH2
              << " m\n";
    EXPECT_LT(rmsH4, 0.03);
    EXPECT_LT(rmsH2, 0.04);
}
