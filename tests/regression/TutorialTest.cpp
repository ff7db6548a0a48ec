// Tutorials as regression tests: each case copied, coarsened, shortened and run; its metrics
// checked against theory or experiment with stated tolerances.

#include "CaseRunner.hpp"
#include "io/Time.hpp"
#include "io/TimeDirectory.hpp"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>

namespace fs = std::filesystem;
using namespace mps;

namespace {

/// The hydrostatic tutorial at L0 = 0.02 m (25 x 25 fluid particles) for 1.5 s, one variant.
struct HydrostaticRun
{
    fs::path caseDir;
    int createStatus = -1, solverStatus = -1;
    test::ProbeSeries probe;
    ParticleSet initial, final;

    scalar endTime = 1.5;

    /// The tutorial with the variant's models, coarse (L0 = 0.02 m, 1.5 s) or as shipped
    /// (L0 = 0.01 m, 3 s).
    explicit HydrostaticRun(const std::string& variant, bool coarse = true)
    {
        caseDir =
            test::copyTutorial("hydrostatic", "hydrostatic-" + variant + (coarse ? "" : "-full"));
        if (coarse)
        {
            test::setEntry(caseDir / "constant" / "particleProperties", "L0", "0.02");
            test::setEntry(caseDir / "system" / "controlDict", "endTime", "1.5");
            test::setEntry(caseDir / "system" / "controlDict", "deltaT", "0.002");
            test::setEntry(caseDir / "system" / "controlDict", "maxDeltaT", "0.002");
        }
        else
            endTime = 3;
        test::setEntry(caseDir / "system" / "controlDict", "writeInterval", "0.5");
        if (variant != "improved")
        {
            const fs::path solution = caseDir / "system" / "mpsSolution";
            std::string text = test::readText(solution);
            text.replace(text.find("mpsModels.improved"), 18, "mpsModels." + variant);
            std::ofstream(solution) << text;
        }
        createStatus = test::runApplication(caseDir, "createParticles");
        solverStatus = test::runApplication(caseDir, "mpsFoam");
        probe = test::readProbes(caseDir / "postProcessing" / "probes" / "0" / "p");
        initial = io::readTimeDirectory(caseDir, "0");
        const auto times = io::Time::listTimes(caseDir);
        final = io::readTimeDirectory(caseDir, times.back().name);
    }

    /// p / (rho g h) at the probe, 0.45 m below the surface.
    std::pair<scalar, scalar> normalisedPressure(scalar from) const
    {
        const scalar rhoGh = 1000 * 9.81 * 0.45;
        const auto [mean, deviation] = probe.statistics(0, from);
        return {mean / rhoGh, deviation / rhoGh};
    }
};

class RegressionHydrostatic : public ::testing::Test
{
protected:
    static void SetUpTestSuite()
    {
        original_ = std::make_unique<HydrostaticRun>("original");
        improved_ = std::make_unique<HydrostaticRun>("improved");
    }
    static void TearDownTestSuite()
    {
        original_.reset();
        improved_.reset();
    }
    static std::unique_ptr<HydrostaticRun> original_, improved_;
};
std::unique_ptr<HydrostaticRun> RegressionHydrostatic::original_;
std::unique_ptr<HydrostaticRun> RegressionHydrostatic::improved_;

constexpr scalar gravityWaveSpeed = 2.2; // sqrt(g H), H = 0.5 m

/// The run finished, lost no particle, and its particles stay near rest: RMS speed below
/// 5 % of sqrt(g H), and the fastest particle below maxShare of it.
void expectAtRest(const HydrostaticRun& run, scalar maxShare)
{
    ASSERT_EQ(run.createStatus, 0) << test::readText(run.caseDir / "log.createParticles");
    ASSERT_EQ(run.solverStatus, 0) << test::readText(run.caseDir / "log.mpsFoam");
    EXPECT_NEAR(run.probe.time.back(), run.endTime, 1e-9);
    EXPECT_EQ(run.final.count(ParticleType::fluid), run.initial.count(ParticleType::fluid));
    EXPECT_EQ(run.final.count(ParticleType::inactive), 0);
    scalar vMax = 0, sum2 = 0;
    for (std::size_t i = 0; i < run.final.size(); ++i)
        if (run.final.isFluid(i))
        {
            vMax = std::max(vMax, run.final.velocity[i].norm());
            sum2 += run.final.velocity[i].squaredNorm();
        }
    const scalar rms = std::sqrt(sum2 / run.final.count(ParticleType::fluid));
    EXPECT_LT(rms, 0.05 * gravityWaveSpeed);
    EXPECT_LT(vMax, maxShare * gravityWaveSpeed);
}

} // namespace

TEST_F(RegressionHydrostatic, originalMpsHoldsRhoGhWithinFivePercentAndOscillatesAboutIt)
{
    // the original MPS oscillates about rho g h (Wu et al. 2014, Fig. 6): measured here (coarse,
    // after 0.75 s) mean 1.004, standard deviation 0.162 (the tutorial at L0 = 0.01 m: 1.029,
    // 0.40, README); the deviation bounded within 30 % of the measured value (the noise is
    // chaotic: another compiler's rounding changes it), so a quiet or a noisier original fails
    expectAtRest(*original_, 0.25);
    const auto [mean, deviation] = original_->normalisedPressure(0.75);
    RecordProperty("meanOriginal", std::to_string(mean));
    RecordProperty("deviationOriginal", std::to_string(deviation));
    std::cout << "original: p/(rho g h) after 0.75 s, mean " << mean << ", standard deviation "
              << deviation << std::endl;
    EXPECT_NEAR(mean, 1.0, 0.05) << "standard deviation " << deviation;
    EXPECT_GT(deviation, 0.11);
    EXPECT_LT(deviation, 0.21);
}

TEST_F(RegressionHydrostatic, improvedMpsWithinThreePercentAndFourTimesSteadier)
{
    // measured after 0.5 s: improved mean 0.974, standard deviation 0.022; the original's 0.141
    // (a factor 6.4; the tutorial at L0 = 0.01 m: 0.030 against 0.40, README): the improved
    // MPS's deviation is asked to be below a quarter of the original's
    expectAtRest(*improved_, 0.1);
    const auto [mean, deviation] = improved_->normalisedPressure(0.5);
    const auto [meanOriginal, deviationOriginal] = original_->normalisedPressure(0.5);
    std::cout << "after 0.5 s, p/(rho g h) mean / standard deviation: improved " << mean << " / "
              << deviation << ", original " << meanOriginal << " / " << deviationOriginal
              << std::endl;
    EXPECT_NEAR(mean, 1.0, 0.03);
    EXPECT_LT(deviation, deviationOriginal / 4) << "original mean " << meanOriginal;
}

/// The tutorial as shipped (L0 = 0.01 m, 3 s) with the enhanced preset (issue 15), run once.
class ValidationHydrostatic : public ::testing::Test
{
protected:
    static void SetUpTestSuite() { enhanced_ = std::make_unique<HydrostaticRun>("enhanced", false); }
    static void TearDownTestSuite() { enhanced_.reset(); }
    static inline std::unique_ptr<HydrostaticRun> enhanced_;
};

TEST_F(ValidationHydrostatic, enhancedHoldsRhoGhWithinOnePercentAndSteadyWithinTwo)
{
    ASSERT_EQ(enhanced_->solverStatus, 0) << test::readText(enhanced_->caseDir / "log.mpsFoam");
    const auto [mean, deviation] = enhanced_->normalisedPressure(0.5);
    std::cout << "enhanced: p/(rho g h) after 0.5 s, mean " << mean << ", standard deviation "
              << deviation << "\n";
    EXPECT_NEAR(mean, 1.0, 0.01);
    EXPECT_LT(deviation, 0.02);
}

TEST_F(ValidationHydrostatic, enhancedStaysAtRestAsTheImprovedMPSDoes)
{
    // the coarse improved MPS's bounds (RegressionHydrostatic): RMS speed below 5 % and the
    // fastest particle below 10 % of sqrt(g H)
    expectAtRest(*enhanced_, 0.1);
}

namespace {

/// Run mpsFoam, expect it to fail (exit status 1), and return its log.
std::string failedRunLog(const fs::path& caseDir)
{
    EXPECT_EQ(test::runApplication(caseDir, "mpsFoam"), 1);
    return test::readText(caseDir / "log.mpsFoam");
}

/// Rewrite the case's 0/ after changing its particles.
void editInitialParticles(const fs::path& caseDir, const std::function<void(ParticleSet&)>& edit)
{
    ParticleSet particles = io::readTimeDirectory(caseDir, "0");
    edit(particles);
    fs::remove_all(caseDir / "0");
    io::writeTimeDirectory(caseDir, "0", particles, {}, io::WriteFormat::ascii, 12);
}


} // namespace

TEST(RegressionRestart, stoppedAndRestartedRunReproducesTheUninterruptedOneBitForBit)
{
    test::expectRestartReproduces(test::coarseHydrostatic("restart-straight", "0.4"),
                                  test::coarseHydrostatic("restart-restarted", "0.4"), "0.2",
                                  "0.4");
}

// The same with BoomerAMG through the coarse Zhou dam break, where the number of PPE rows
// changes from step to step (issue 16: a hierarchy built each solve, setupInterval 1, keeps a
// restarted run bit for bit)
TEST(RegressionRestart, boomerAMGDamBreakRestartsBitForBit)
{
    auto prepare = [](const std::string& name) {
        const fs::path caseDir = test::copyTutorial("damBreak", name);
        test::setEntry(caseDir / "constant" / "particleProperties", "L0", "0.02");
        test::setEntry(caseDir / "system" / "controlDict", "writeInterval", "0.05");
        test::setEntry(caseDir / "system" / "mpsSolution", "solver", "BoomerAMG");
        return caseDir;
    };
    const fs::path straight = prepare("restart-amg-straight");
    test::expectRestartReproduces(straight, prepare("restart-amg-restarted"), "0.1", "0.15");
    EXPECT_NE(test::readText(straight / "log.mpsFoam").find("Selecting pressure solver BoomerAMG"),
              std::string::npos);
}

// The weakly compressible scheme through the coarse Zhou dam break: its density is state (rho
// in each time directory), not rebuilt from the clamped pressure, so the restarted run goes on
// bit for bit
TEST(RegressionRestart, weaklyCompressibleDamBreakRestartsBitForBit)
{
    auto prepare = [](const std::string& name) {
        const fs::path caseDir = test::copyTutorial("damBreak", name);
        test::setEntry(caseDir / "constant" / "particleProperties", "L0", "0.02");
        test::setEntry(caseDir / "system" / "controlDict", "writeInterval", "0.05");
        fs::copy_file(caseDir / "system" / "mpsSolution.weaklyCompressible",
                      caseDir / "system" / "mpsSolution", fs::copy_options::overwrite_existing);
        return caseDir;
    };
    const fs::path straight = prepare("restart-wc-straight");
    const fs::path restarted = prepare("restart-wc-restarted");
    test::expectRestartReproduces(straight, restarted, "0.05", "0.1");
    EXPECT_TRUE(fs::exists(restarted / "0.05" / "rho"));
    EXPECT_NE(test::readText(restarted / "log.mpsFoam").find("density from the start time's rho"),
              std::string::npos);
    // the example file's one search a step (3 substeps a step at L0 = 0.02 m, 200 steps)
    EXPECT_NE(test::readText(straight / "log.mpsFoam")
                  .find("Neighbour lists (neighbourSkin): 200 substeps searched, 400 filtered"),
              std::string::npos);
}

namespace {

/// The .vtp file, read back by VTK's reader, holds the time directory's active particles, each
/// once, with its position, p and U by id bit for bit (both binary doubles).
void expectVTKHoldsTheTimeDirectory(const fs::path& vtp, const fs::path& caseDir,
                                    const std::string& time)
{
    SCOPED_TRACE(vtp.filename().string());
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(vtp.c_str());
    reader->Update();
    vtkPolyData* data = reader->GetOutput();
    const ParticleSet written = io::readTimeDirectory(caseDir, time);
    const auto active =
        static_cast<vtkIdType>(written.size()) - written.count(ParticleType::inactive);
    ASSERT_GT(active, 0);
    ASSERT_EQ(data->GetNumberOfPoints(), active) << "points against active particles";
    vtkDataArray* id = data->GetPointData()->GetArray("id");
    vtkDataArray* p = data->GetPointData()->GetArray("p");
    vtkDataArray* U = data->GetPointData()->GetArray("U");
    ASSERT_NE(id, nullptr);
    ASSERT_NE(p, nullptr);
    ASSERT_NE(U, nullptr);
    std::map<label, std::size_t> indexOf;
    for (std::size_t i = 0; i < written.size(); ++i)
        if (written.type[i] != ParticleType::inactive) indexOf[written.id[i]] = i;
    std::map<label, int> seen;
    std::size_t unknown = 0, position = 0, pressure = 0, velocity = 0;
    for (vtkIdType k = 0; k < data->GetNumberOfPoints(); ++k)
    {
        const auto particle = static_cast<label>(id->GetTuple1(k));
        ++seen[particle];
        const auto found = indexOf.find(particle);
        if (found == indexOf.end())
        {
            ++unknown;
            continue;
        }
        const std::size_t i = found->second;
        double r[3], v[3];
        data->GetPoint(k, r);
        U->GetTuple(k, v);
        position += Vector(r[0], r[1], r[2]) != written.position[i];
        velocity += Vector(v[0], v[1], v[2]) != written.velocity[i];
        pressure += p->GetTuple1(k) != written.pressure[i];
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(active)) << "a particle written twice";
    EXPECT_EQ(unknown, 0u) << "ids not in the time directory";
    EXPECT_EQ(position, 0u) << "positions differing, of " << active;
    EXPECT_EQ(pressure, 0u) << "p differing, of " << active;
    EXPECT_EQ(velocity, 0u) << "U differing, of " << active;
}

} // namespace

TEST(RegressionMpsToVTK, convertsEveryTimeDirectoryIntoOneSeries)
{
    const fs::path caseDir = test::coarseHydrostatic("mpsToVTK", "0.3");
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    ASSERT_EQ(test::runApplication(caseDir, "mpsFoam"), 0);
    fs::remove_all(caseDir / "VTK");
    ASSERT_EQ(test::runApplication(caseDir, "mpsToVTK"), 0);
    const auto times = io::Time::listTimes(caseDir);
    ASSERT_EQ(times.size(), 4u); // 0, 0.1, 0.2, 0.3
    const std::string pvd = test::readText(caseDir / "VTK" / "mpsToVTK.pvd");
    for (const auto& t : times)
    {
        const auto state = io::readTimeState(caseDir, t.name, t.value);
        const std::string file = "mpsToVTK_" + std::to_string(state.index) + ".vtp";
        EXPECT_TRUE(fs::exists(caseDir / "VTK" / file)) << file;
        EXPECT_NE(pvd.find("file=\"" + file + "\""), std::string::npos) << file;
        expectVTKHoldsTheTimeDirectory(caseDir / "VTK" / file, caseDir, t.name);
    }
}

TEST(RegressionSignals, sigtermWritesTheCurrentTimeAndExitsCleanly)
{
    const fs::path caseDir = test::coarseHydrostatic("sigterm", "100");
    test::setEntry(caseDir / "system" / "controlDict", "writeInterval", "50");
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    EXPECT_EQ(test::runAndSignal(caseDir, "TERM", "2"), 0);
    const std::string log = test::readText(caseDir / "log.mpsFoam");
    EXPECT_NE(log.find("Received signal 15: writing the current time and stopping"),
              std::string::npos);
    const auto times = io::Time::listTimes(caseDir);
    ASSERT_EQ(times.size(), 2u); // 0 and the time it stopped at
    EXPECT_GT(times.back().value, 0);
    EXPECT_LT(times.back().value, 50);
    EXPECT_EQ(io::readTimeDirectory(caseDir, times.back().name).size(),
              io::readTimeDirectory(caseDir, "0").size());
}

TEST(RegressionBlowUp, divergenceIsReportedAndNothingCorruptIsWritten)
{
    // a step forty times too long for L0 = 0.02 m: particles run away within a few steps
    const fs::path caseDir = test::coarseHydrostatic("blowUp", "2");
    test::setEntry(caseDir / "system" / "controlDict", "deltaT", "0.08");
    test::setEntry(caseDir / "system" / "controlDict", "maxDeltaT", "0.08");
    test::setEntry(caseDir / "system" / "controlDict", "writeInterval", "1");
    // no collision model (the improved MPS's collisions would slow the runaway)
    const fs::path models = caseDir / "system" / "mpsModels.improved";
    std::string text = test::readText(models);
    text.replace(text.find("Wu2014;"), 7, "none;");
    std::ofstream(models) << text;
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    const std::string log = failedRunLog(caseDir);
    EXPECT_NE(log.find("Selecting collision model none"), std::string::npos);
    EXPECT_NE(log.find("--> FATAL ERROR: the solution has diverged: particle id "),
              std::string::npos) << log;
    EXPECT_NE(log.find("nothing was written for it; the last written time 0 is intact"),
              std::string::npos);
    EXPECT_EQ(io::Time::listTimes(caseDir).size(), 1u);
}

// A pressure solve that reaches maxIter stops the run with the solver's numbers, whichever
// solver (issue 16: hypre's failure reported as PCG's), and the last written time is intact.
TEST(RegressionBlowUp, unconvergedPressureStopsTheRun)
{
    for (const std::string solver : {"PCG", "BoomerAMG"})
    {
        const fs::path caseDir = test::coarseHydrostatic("unconverged-" + solver, "1");
        test::setEntry(caseDir / "system" / "mpsSolution", "solver", solver);
        test::setEntry(caseDir / "system" / "mpsSolution", "tolerance", "1e-14");
        test::setEntry(caseDir / "system" / "mpsSolution", "maxIter", "2");
        ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
        const std::string log = failedRunLog(caseDir);
        const std::string name = solver == "PCG" ? "DPCG" : "BoomerAMGPCG";
        EXPECT_NE(log.find("--> FATAL ERROR: the pressure solver did not converge: " + name +
                           " stopped after 2 iterations at a normalised residual of "),
                  std::string::npos)
            << log;
        EXPECT_NE(log.find("; system/mpsSolution, pressure: tolerance, maxIter)"),
                  std::string::npos);
        EXPECT_NE(log.find("the last written time 0 is intact"), std::string::npos) << log;
        EXPECT_EQ(io::Time::listTimes(caseDir).size(), 1u);
    }
}

TEST(RegressionBlowUp, runawayParticleWithAdjustableStepIsReported)
{
    // with adjustTimeStep the Courant limit follows a runaway particle down without end: the
    // run must stop with the fastest speed named instead of creeping on at 1e-15 s steps
    const fs::path caseDir = test::coarseHydrostatic("runaway", "1");
    test::setEntry(caseDir / "system" / "controlDict", "adjustTimeStep", "yes");
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    editInitialParticles(caseDir, [](ParticleSet& particles) {
        std::size_t fluid = 0;
        while (!particles.isFluid(fluid)) ++fluid;
        particles.velocity[fluid] = Vector(1e7, 0, 0); // Courant limit 2e-10 s < 1e-6 maxDeltaT
    });
    const std::string log = failedRunLog(caseDir);
    EXPECT_NE(log.find("--> FATAL ERROR: the solution has diverged: the Courant limit has cut "
                       "deltaT to "),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("(the fastest particle moves at 1e+07 m/s) at time 0; the last written "
                       "time 0 is intact"),
              std::string::npos)
        << log;
    EXPECT_EQ(io::Time::listTimes(caseDir).size(), 1u);
}

TEST(RegressionBlowUp, runEndsWithAnErrorWhenNoFluidIsLeft)
{
    // the whole column thrown upwards out of the open tank, through the top of the domain
    const fs::path caseDir = test::coarseHydrostatic("allEscape", "1");
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    editInitialParticles(caseDir, [](ParticleSet& particles) {
        for (std::size_t i = 0; i < particles.size(); ++i)
            if (particles.isFluid(i)) particles.velocity[i] = Vector(0, 5, 0);
    });
    const std::string log = failedRunLog(caseDir);
    EXPECT_NE(log.find("--> FATAL ERROR: no fluid particle is left: all 625 have left the domain "
                       "(constant/particleProperties, domain)"),
              std::string::npos)
        << log;
}

TEST(RegressionKill, sigkillDuringWritesLeavesOnlyCompleteTimesAndRestartContinues)
{
    // 2500 fluid particles written in ASCII at every step: writing takes a good part of each
    // step, so a SIGKILL lands inside a write within a few tries (more on a loaded machine:
    // it took more than 20 once while a benchmark ran beside it; the loop ends at the first)
    const fs::path caseDir = test::coarseHydrostatic("sigkill", "100");
    test::setEntry(caseDir / "constant" / "particleProperties", "L0", "0.01");
    test::setEntry(caseDir / "system" / "controlDict", "writeControl", "timeStep");
    test::setEntry(caseDir / "system" / "controlDict", "writeInterval", "1");
    test::setEntry(caseDir / "system" / "controlDict", "writeFormat", "ascii");
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    const std::size_t particles = io::readTimeDirectory(caseDir, "0").size();
    int kills = 0, killedMidWrite = 0;
    while (killedMidWrite == 0 && kills < 60)
    {
        ++kills;
        test::runAndSignal(caseDir, "KILL", std::to_string(0.8 + 0.037 * kills), "kill");
        for (const auto& entry : fs::directory_iterator(caseDir))
            if (entry.path().filename().string().ends_with(".writing")) ++killedMidWrite;
        // whatever was killed, every time that restart could pick is complete
        for (const auto& t : io::Time::listTimes(caseDir))
        {
            ParticleSet p;
            ASSERT_NO_THROW(p = io::readTimeDirectory(caseDir, t.name)) << "time " << t.name;
            ASSERT_EQ(p.size(), particles);
        }
    }
    std::cout << "SIGKILL landed inside a write after " << kills << " kill(s)\n";
    EXPECT_GT(killedMidWrite, 0) << "no kill landed inside a write in " << kills << " tries";

    // restart picks the newest complete time, not the half-written one, and finishes
    const auto latest = io::Time::listTimes(caseDir).back();
    test::setEntry(caseDir / "system" / "controlDict", "endTime",
                   std::to_string(latest.value + 0.005));
    EXPECT_EQ(test::runApplication(caseDir, "mpsFoam"), 0);
    EXPECT_NE(test::readText(caseDir / "log.mpsFoam").find("Reading particles from time " + latest.name),
              std::string::npos);
}

TEST(RegressionKill, killedAndRestartedRunReproducesTheUninterruptedOne)
{
    for (const char* threads : {"OMP_NUM_THREADS=1", "OMP_NUM_THREADS=2"})
    {
        const std::string tag = threads[16] == '1' ? "1" : "2";
        const fs::path straight = test::coarseHydrostatic("kill-straight-" + tag, "3");
        ASSERT_EQ(test::runApplication(straight, "createParticles"), 0);
        ASSERT_EQ(test::runApplication(straight, "mpsFoam", "", threads), 0);

        const fs::path killed = test::coarseHydrostatic("kill-killed-" + tag, "3");
        ASSERT_EQ(test::runApplication(killed, "createParticles"), 0);
        test::runAndSignal(killed, "KILL", "0.7", "kill", threads);
        const auto left = io::Time::listTimes(killed).back();
        ASSERT_LT(left.value, 3) << "the run ended before it was killed";
        ASSERT_EQ(test::runApplication(killed, "mpsFoam", "", threads), 0);

        // deterministic for a given thread count: bit for bit, not just within round-off
        EXPECT_EQ(test::particlesDiffering(io::readTimeDirectory(straight, "3"),
                                     io::readTimeDirectory(killed, "3")),
                  0u)
            << threads << ", killed at " << left.name;
    }
}

namespace {

/// Replace the functions { } of the case's controlDict (the last entry of the file) by entries.
void setFunctions(const fs::path& caseDir, const std::string& entries)
{
    const fs::path file = caseDir / "system" / "controlDict";
    std::string text = test::readText(file);
    text.erase(text.find("\nfunctions"));
    std::ofstream(file) << text << "\nfunctions\n{\n" << entries << "}\n";
}

/// A probes entry at three points of the tank, written with the solution.
std::string probesEntry(const std::string& name)
{
    return "    " + name +
           "\n    {\n        type probes;\n        writeControl writeTime;\n"
           "        fields (p U);\n"
           "        probeLocations ((0.25 0.05 0) (0.1 0.3 0) (0.45 0.45 0));\n    }\n";
}

/// The largest relative difference between the rows of probe and those of reference at
/// reference's times (each must be in probe); infinity if one is missing.
scalar largestDifference(const test::ProbeSeries& probe, const test::ProbeSeries& reference)
{
    scalar largest = 0;
    for (std::size_t i = 0; i < reference.time.size(); ++i)
    {
        const auto row = std::find_if(probe.time.begin(), probe.time.end(), [&](scalar t) {
            return std::abs(t - reference.time[i]) < 1e-12;
        });
        if (row == probe.time.end()) return std::numeric_limits<scalar>::infinity();
        const auto& values = probe.values[static_cast<std::size_t>(row - probe.time.begin())];
        if (values.size() != reference.values[i].size())
            return std::numeric_limits<scalar>::infinity();
        for (std::size_t k = 0; k < values.size(); ++k)
        {
            const scalar a = values[k], b = reference.values[i][k];
            if (a != b)
                largest = std::max(largest, std::abs(a - b) / std::max(std::abs(a), std::abs(b)));
        }
    }
    return largest;
}

} // namespace

TEST(RegressionPostProcess, probeAddedAfterTheRunGivesTheInRunValuesAtTheWrittenTimes)
{
    // binary time directories: the particles post-processing reads are the doubles the probe
    // sampled during the run (ASCII would be exact too: p, U and position are always written
    // with 17 digits)
    const fs::path caseDir = test::coarseHydrostatic("postProcess", "0.12");
    test::setEntry(caseDir / "system" / "controlDict", "writeInterval", "0.04");
    test::setEntry(caseDir / "system" / "controlDict", "writeFormat", "binary");
    setFunctions(caseDir, probesEntry("inRun"));
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    ASSERT_EQ(test::runApplication(caseDir, "mpsFoam", "", "OMP_NUM_THREADS=1"), 0)
        << test::readText(caseDir / "log.mpsFoam");

    setFunctions(caseDir, probesEntry("inRun") + probesEntry("added"));
    ASSERT_EQ(test::runApplication(caseDir, "postProcess", "-func added"), 0)
        << test::readText(caseDir / "log.postProcess");

    const fs::path inRun = caseDir / "postProcessing" / "inRun" / "0";
    const fs::path added = caseDir / "postProcessing" / "added" / "0";
    for (const char* field : {"p", "U"})
    {
        const auto during = test::readProbes(inRun / field);
        const auto after = test::readProbes(added / field);
        // the in-run file is untouched: 0.04, 0.08, 0.12, as the run writes after its steps
        ASSERT_EQ(during.time.size(), 3u) << field;
        ASSERT_EQ(after.time.size(), 4u) << field; // and 0: every saved time
        EXPECT_EQ(after.time.front(), 0.0);
        // both files print 8 significant digits of values computed from the same doubles
        const scalar difference = largestDifference(after, during);
        std::cout << "post-processed probe " << field << ": largest relative difference "
                  << difference << " over " << during.time.size() << " times" << std::endl;
        RecordProperty(std::string("difference_") + field, std::to_string(difference));
        EXPECT_LE(difference, 1e-9) << field;
    }

    // -latestTime: one row, under the time it starts from
    ASSERT_EQ(test::runApplication(caseDir, "postProcess", "-func added -latestTime"), 0);
    const auto latest = test::readProbes(caseDir / "postProcessing" / "added" / "0.12" / "p");
    ASSERT_EQ(latest.time.size(), 1u);
    EXPECT_LE(largestDifference(test::readProbes(inRun / "p"), latest), 1e-9);

    // the same through the solver, as OpenFOAM's <solver> -postProcess
    fs::remove_all(caseDir / "postProcessing" / "added" / "0.12");
    ASSERT_EQ(test::runApplication(caseDir, "mpsFoam", "-postProcess -func added -latestTime"), 0);
    const auto bySolver = test::readProbes(caseDir / "postProcessing" / "added" / "0.12" / "p");
    ASSERT_EQ(bySolver.time.size(), 1u);
    EXPECT_LE(largestDifference(test::readProbes(inRun / "p"), bySolver), 1e-9);
    EXPECT_EQ(test::runApplication(caseDir, "mpsFoam", "-func added"), 1);
    EXPECT_NE(test::readText(caseDir / "log.mpsFoam")
                  .find("-func selects what -postProcess runs on; without -postProcess it has no "
                        "meaning"),
              std::string::npos);
}

TEST(RegressionPostProcess, unknownFunctionIsAnErrorListingTheNames)
{
    const fs::path caseDir = test::coarseHydrostatic("postProcessUnknown", "0.1");
    setFunctions(caseDir, probesEntry("inRun") + probesEntry("added"));
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    EXPECT_EQ(test::runApplication(caseDir, "postProcess", "-func nonexistent"), 1);
    const std::string log = test::readText(caseDir / "log.postProcess");
    EXPECT_NE(log.find("--> FATAL ERROR: Unknown function object 'nonexistent' in dictionary "
                       "\"system/controlDict/functions\"\n\nValid function object words are :\n"
                       "2\n(\n    inRun\n    added\n)\n"),
              std::string::npos)
        << log;
    EXPECT_FALSE(fs::exists(caseDir / "postProcessing"));
}
