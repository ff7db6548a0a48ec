// mpsFoam -parallel under mpirun -np 2 (docs/parallel.md), seconds each, skipped where there
// is no mpirun:
//   the coarse hydrostatic tank and the coarse Zhou dam break over their first 100 steps on
//   one rank (serial, BoomerAMG) and on two: the same particles at every write, fields equal
//   to 1e-9 (the pressure solved to 1e-11, so that what differs is the decomposition's, not
//   the solver's own error, which is of the order of its tolerance); the function objects'
//   rows (postProcessing/), which two ranks reduce from their partial results, the serial
//   rows within the same tolerance;
//   the same for the coarse 3-D dam break with the box over 30 steps;
//   the -np 2 runs' VTK: a .pvtp per time whose 2 pieces, read by VTK, hold the serial run's
//   particles with the time directory's p; paraMPS writes the same state for both runs;
//   a -np 2 run killed (SIGKILL, every rank) and restarted gives the uninterrupted one bit for
//   bit (the run is cut anew at every write, as a restart cuts it);
//   a restart with another rank count (1 then 2, 2 then 1) gives the straight serial run;
//   bad input, mpirun without -parallel among it: each a clear error and exit status 1.

#include "CaseRunner.hpp"
#include "io/FieldIO.hpp"
#include "io/Time.hpp"
#include "io/TimeDirectory.hpp"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPPolyDataReader.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

using namespace mps;
namespace fs = std::filesystem;

namespace {

const std::string pressureSolverTolerance = "1e-11";

bool haveMpirun()
{
    return std::system("command -v mpirun > /dev/null 2>&1") == 0;
}

/// mpirun -np np mpsFoam -case caseDir -parallel, logged to log.<logName>.
test::CommandResult runParallel(const fs::path& caseDir, int np, const std::string& logName)
{
    const std::string command =
        "OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(np) +
        " " + std::string(MPS_BIN_DIR) + "/mpsFoam -case " + test::quoted(caseDir) + " -parallel";
    return test::runCommand(command, caseDir / ("log." + logName));
}

/// The pressure solved by BoomerAMG (the solver that takes a distributed matrix).
void useBoomerAMG(const fs::path& caseDir)
{
    test::setEntry(caseDir / "system" / "mpsSolution", "solver", "BoomerAMG");
}

/// BoomerAMG, far below the tolerance of the comparison.
void useBoomerAMGConverged(const fs::path& caseDir)
{
    useBoomerAMG(caseDir);
    test::setEntry(caseDir / "system" / "mpsSolution", "tolerance", pressureSolverTolerance);
}

/// How far two runs' particles are apart at one time, matched by id.
struct Difference
{
    std::size_t missing = 0;  ///< ids in one and not the other, or of another type
    scalar position = 0;      ///< max |r_a - r_b| [m]
    scalar velocity = 0;      ///< max |v_a - v_b| [m/s]
    scalar pressure = 0;      ///< max |p_a - p_b| [Pa]
    scalar pressureScale = 0; ///< max |p_a| [Pa]
    scalar density = 0;       ///< max |rho_a - rho_b| [kg/m^3] (the weakly compressible scheme)
};

Difference compare(const ParticleSet& a, const ParticleSet& b)
{
    Difference d;
    std::map<label, std::size_t> indexOf;
    for (std::size_t j = 0; j < b.size(); ++j)
        indexOf[b.id[j]] = j;
    d.missing = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const auto found = indexOf.find(a.id[i]);
        if (found == indexOf.end() || b.type[found->second] != a.type[i])
        {
            ++d.missing;
            continue;
        }
        const std::size_t j = found->second;
        d.position = std::max(d.position, (a.position[i] - b.position[j]).norm());
        d.velocity = std::max(d.velocity, (a.velocity[i] - b.velocity[j]).norm());
        d.pressure = std::max(d.pressure, std::abs(a.pressure[i] - b.pressure[j]));
        d.pressureScale = std::max(d.pressureScale, std::abs(a.pressure[i]));
        d.density = std::max(d.density, std::abs(a.density[i] - b.density[j]));
    }
    return d;
}

label count(const ParticleSet& p, ParticleType t)
{
    return static_cast<label>(std::count(p.type.begin(), p.type.end(), t));
}

/// The coarse Zhou dam break (L0 = 0.02 m, the tutorial's 0.0005 s steps) copied as name, to
/// endTime, written every writeInterval, its PPE solved by BoomerAMG to 1e-11.
fs::path coarseDamBreak(const std::string& name, const std::string& endTime,
                        const std::string& writeInterval)
{
    const fs::path caseDir = test::copyTutorial("damBreak", name);
    test::setEntry(caseDir / "constant" / "particleProperties", "L0", "0.02");
    test::setEntry(caseDir / "system" / "controlDict", "endTime", endTime);
    test::setEntry(caseDir / "system" / "controlDict", "writeInterval", writeInterval);
    useBoomerAMGConverged(caseDir);
    return caseDir;
}

/// The (time, file) entries of VTK/<case>.pvd, in order.
std::vector<std::pair<std::string, std::string>> series(const fs::path& caseDir)
{
    const std::string text =
        test::readText(caseDir / "VTK" / (caseDir.filename().string() + ".pvd"));
    const std::regex item(R"re(<DataSet timestep="([^"]+)"[^>]*file="([^"]+)")re");
    std::vector<std::pair<std::string, std::string>> entries;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), item);
         it != std::sregex_iterator(); ++it)
        entries.emplace_back((*it)[1].str(), (*it)[2].str());
    return entries;
}

/// The VTK output of a -np 2 run: its .pvd names a .pvtp at every time (the serial run's a
/// .vtp); the last, read by VTK's vtkXMLPPolyDataReader, has 2 pieces holding the serial run's
/// active particles at that time, each once, and their p is the parallel run's time directory's
/// by id, bit for bit (both binary doubles).
void expectPiecesHoldTheTimeDirectory(const fs::path& serial, const fs::path& parallel)
{
    const auto serialSeries = series(serial);
    const auto parallelSeries = series(parallel);
    ASSERT_EQ(serialSeries.size(), parallelSeries.size());
    for (std::size_t k = 0; k < serialSeries.size(); ++k)
    {
        EXPECT_TRUE(serialSeries[k].second.ends_with(".vtp")) << serialSeries[k].second;
        EXPECT_TRUE(parallelSeries[k].second.ends_with(".pvtp")) << parallelSeries[k].second;
    }
    const std::string last = io::Time::listTimes(parallel).back().name;
    ASSERT_EQ(std::stod(parallelSeries.back().first), std::stod(last));

    vtkNew<vtkXMLPPolyDataReader> reader;
    reader->SetFileName((parallel / "VTK" / parallelSeries.back().second).c_str());
    reader->Update();
    EXPECT_EQ(reader->GetNumberOfPieces(), 2);
    vtkPolyData* data = reader->GetOutput();
    const ParticleSet written = io::readTimeDirectory(parallel, last);
    const ParticleSet serialWritten = io::readTimeDirectory(serial, last);
    const auto active = static_cast<vtkIdType>(
        serialWritten.size() - static_cast<std::size_t>(count(serialWritten, ParticleType::inactive)));
    ASSERT_EQ(data->GetNumberOfPoints(), active);
    vtkDataArray* id = data->GetPointData()->GetArray("id");
    vtkDataArray* p = data->GetPointData()->GetArray("p");
    ASSERT_NE(id, nullptr);
    ASSERT_NE(p, nullptr);
    std::map<label, scalar> pressureOf;
    for (std::size_t i = 0; i < written.size(); ++i)
        pressureOf[written.id[i]] = written.pressure[i];
    std::map<label, int> seen;
    std::size_t differing = 0;
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
    {
        const auto particle = static_cast<label>(id->GetTuple1(i));
        ++seen[particle];
        const auto found = pressureOf.find(particle);
        differing += found == pressureOf.end() || found->second != p->GetTuple1(i);
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(active)) << "a particle in two pieces";
    EXPECT_EQ(differing, 0u) << "of " << active << " particles at t = " << last;
}

/// paraMPS reads a series of .pvtp pieces as one of .vtp files: the state it writes for the
/// -np 2 run is the serial run's (the same colour range, from the largest p of the first time
/// over the pieces, and the same camera, from the bounds of every piece), case names aside.
void expectParaMPSStatesAgree(const fs::path& serial, const fs::path& parallel)
{
    std::string states[2];
    const fs::path cases[2] = {serial, parallel};
    for (int k = 0; k < 2; ++k)
    {
        const auto run = test::runCommand(
            test::quoted(fs::path(MPS_SOURCE_DIR) / "bin" / "paraMPS") + " -stateOnly -case " +
                test::quoted(cases[k]),
            cases[k] / "log.paraMPS");
        ASSERT_EQ(run.status, 0) << run.output;
        states[k] = std::regex_replace(
            test::readText(cases[k] / (cases[k].filename().string() + ".pvsm")),
            std::regex(cases[k].filename().string()), "CASE");
    }
    EXPECT_EQ(states[0], states[1]);
}

/// The comment lines ('#') of a function object's output file.
std::vector<std::string> headerLines(const fs::path& file)
{
    std::vector<std::string> header;
    std::istringstream in(test::readText(file));
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] == '#') header.push_back(line);
    return header;
}

/// What a function object's output file holds, by its name, and the significant digits it is
/// written with (Probes.cpp, PressureSensor.cpp: 8; the others 10).
struct OutputKind
{
    enum Quantity { pressure, velocity, length, count, load } quantity;
    int digits;
};
const std::map<std::string, OutputKind> outputKinds{
    {"p", {OutputKind::pressure, 8}},                 // probes, pressureSensor
    {"U", {OutputKind::velocity, 8}},                 // probes
    {"waterHeight.dat", {OutputKind::length, 10}},    // waterHeight
    {"surgeFront.dat", {OutputKind::length, 10}},     // surgeFront
    {"freeSurfaceStatistics.dat", {OutputKind::count, 10}},
    {"force.dat", {OutputKind::load, 8}},             // forces
    {"moment.dat", {OutputKind::load, 8}},
};

/// Every file under serial's postProcessing/ has its twin under parallel's, with the same
/// header and times, row for row, and values within the fields' tolerance (tol = 1e-9):
/// pressures within tol max|p| (pressureScale: the largest |p| of the serial fields written),
/// lengths (water heights, surge front) within tol L0, velocities, forces and moments within
/// tol of the file's largest component, counts (freeSurfaceStatistics) equal; plus one unit in the last digit
/// written, since two values that close can round to neighbouring printed numbers.
void expectFunctionObjectsAgree(const fs::path& serial, const fs::path& parallel, scalar L0,
                                scalar pressureScale, scalar tolerance)
{
    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(serial / "postProcessing"))
    {
        if (!entry.is_regular_file()) continue;
        const fs::path relative = fs::relative(entry.path(), serial);
        const fs::path twin = parallel / relative;
        ASSERT_TRUE(fs::exists(twin)) << relative;
        ASSERT_TRUE(outputKinds.count(relative.filename().string())) << relative;
        const OutputKind kind = outputKinds.at(relative.filename().string());
        EXPECT_EQ(headerLines(entry.path()), headerLines(twin)) << relative;
        const test::ProbeSeries a = test::readProbes(entry.path());
        const test::ProbeSeries b = test::readProbes(twin);
        ASSERT_EQ(a.time, b.time) << relative;
        ASSERT_GE(a.time.size(), 3u) << relative;
        scalar largest = 0;
        for (const auto& row : a.values)
            for (const scalar v : row) largest = std::max(largest, std::abs(v));
        const scalar scale = kind.quantity == OutputKind::pressure ? pressureScale
                             : kind.quantity == OutputKind::length ? L0
                             : kind.quantity == OutputKind::velocity ? largest
                             : kind.quantity == OutputKind::load     ? largest
                                                                     : 0.0;
        scalar worst = 0;
        for (std::size_t i = 0; i < a.time.size(); ++i)
        {
            ASSERT_EQ(a.values[i].size(), b.values[i].size()) << relative << " t = " << a.time[i];
            for (std::size_t k = 0; k < a.values[i].size(); ++k)
            {
                const scalar va = a.values[i][k], vb = b.values[i][k];
                const scalar magnitude = std::max(std::abs(va), std::abs(vb));
                const scalar lastDigit =
                    kind.quantity == OutputKind::count || magnitude == 0
                        ? 0.0
                        : std::pow(10.0, std::floor(std::log10(magnitude)) - (kind.digits - 1));
                EXPECT_LE(std::abs(va - vb), tolerance * scale + lastDigit)
                    << relative << " t = " << a.time[i] << " column " << k << ": " << va
                    << " (1 rank) " << vb << " (2 ranks)";
                worst = std::max(worst, std::abs(va - vb));
            }
        }
        std::cout << relative.string() << ": " << a.time.size() << " rows, max difference "
                  << worst << "\n";
        ++files;
    }
    EXPECT_GT(files, 0u);
}

/// To the dam break's function objects (its wall probes, sensors and gauges are dry in the
/// first 100 steps; its surge front is not), ones in the water that some rank boundary cuts
/// wherever the cut at equal particle counts falls: probes (p and U) along x every 0.04 m,
/// closer than their radius (2.1 L0 = 0.042 m), pressure sensors on the floor every 0.08 m
/// (0.09 m wide), water-height gauges every 0.05 m, and freeSurfaceStatistics.
void addAcrossTheCut(const fs::path& controlDict)
{
    std::ostringstream probes, sensors, gauges;
    for (int k = 0; k < 32; ++k) probes << " (" << 0.02 + 0.04 * k << " 0.1 0)";
    for (int k = 0; k < 16; ++k) sensors << " (" << 0.04 + 0.08 * k << " 0 0)";
    for (int k = 0; k < 26; ++k) gauges << " " << 0.025 + 0.05 * k;
    const std::string entries =
        "    columnProbes { type probes; fields (p U); probeLocations (" + probes.str() +
        "); }\n    floorSensors { type pressureSensor; sensors (" + sensors.str() +
        "); normal (0 1 0); size 0.09; }\n    columnHeights { type waterHeight; gauges (" +
        gauges.str() + "); }\n    surfaceStatistics { type freeSurfaceStatistics; }\n";
    std::string text = test::readText(controlDict);
    const std::string opening = "functions\n{\n";
    const auto at = text.find(opening);
    ASSERT_NE(at, std::string::npos) << controlDict;
    text.insert(at + opening.size(), entries);
    std::ofstream(controlDict, std::ios::binary) << text;
}

/// The same times written by both runs, and at each the same particles with
/// |p_a - p_b| <= 1e-9 max|p| and |r_a - r_b| <= 1e-9 L0 (see expectOneAndTwoRanksAgree).
/// largestPressure, if given, receives the largest |p| of the reference's writes.
void expectAgreeAtEveryWrite(const fs::path& reference, const fs::path& other, scalar L0,
                             scalar* largestPressure = nullptr)
{
    const scalar tolerance = 1e-9;
    const scalar pressureTolerance = tolerance, positionTolerance = tolerance;
    const auto times = io::Time::listTimes(reference);
    const auto otherTimes = io::Time::listTimes(other);
    ASSERT_EQ(times.size(), otherTimes.size());
    ASSERT_GE(times.size(), 3u);
    for (std::size_t k = 0; k < times.size(); ++k)
    {
        ASSERT_EQ(times[k].name, otherTimes[k].name);
        const ParticleSet a = io::readTimeDirectory(reference, times[k].name);
        const ParticleSet b = io::readTimeDirectory(other, times[k].name);
        EXPECT_EQ(a.size(), b.size()) << "t = " << times[k].name;
        EXPECT_EQ(count(a, ParticleType::fluid), count(b, ParticleType::fluid))
            << "t = " << times[k].name;
        const Difference d = compare(a, b);
        if (largestPressure) *largestPressure = std::max(*largestPressure, d.pressureScale);
        EXPECT_EQ(d.missing, 0u) << "t = " << times[k].name;
        EXPECT_LE(d.pressure, pressureTolerance * d.pressureScale)
            << "t = " << times[k].name << ": max |p| " << d.pressureScale;
        EXPECT_LE(d.position, positionTolerance * L0) << "t = " << times[k].name;
        EXPECT_EQ(a.hasDensity(), b.hasDensity()) << "t = " << times[k].name;
        EXPECT_LE(d.density, tolerance * 1000) << "t = " << times[k].name;
        std::cout << "t = " << times[k].name << ": max |dp| " << d.pressure << " Pa of "
                  << d.pressureScale << ", max |dr| " << d.position << " m, max |dv| " << d.velocity
                  << " m/s\n";
    }
    EXPECT_EQ(io::readTimeState(reference, times.back().name, 0).index,
              io::readTimeState(other, times.back().name, 0).index);
}

/// Run serial on one rank (no -parallel) and parallel, a copy of it, on two; compare every
/// written time: |p_1 - p_2| <= tol max|p|, |r_1 - r_2| <= tol L0 with tol = 1e-9. Both solve
/// the PPE to a relative residual of 1e-11 (pressureSolverTolerance): solved to the comparison
/// tolerance itself, the two solutions differ by the solver's own error, which is of the order
/// of its tolerance (the dam break solved to 1e-9 differed by 1.09e-9 of max p at one write,
/// solved to 1e-5 by 1.2e-5) and would hide a decomposition error of that size. Then the
/// VTK pieces, and the function objects' rows by expectFunctionObjectsAgree with the same
/// tolerance.
void expectOneAndTwoRanksAgree(const fs::path& serial, const fs::path& parallel, scalar L0)
{
    ASSERT_EQ(test::runApplication(serial, "createParticles"), 0);
    ASSERT_EQ(test::runApplication(serial, "mpsFoam", "", "OMP_NUM_THREADS=1"), 0);
    ASSERT_EQ(test::runApplication(parallel, "createParticles"), 0);
    const auto run = runParallel(parallel, 2, "mpsFoam");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("Particles per rank:"), std::string::npos);

    scalar pressureScale = 0;
    expectAgreeAtEveryWrite(serial, parallel, L0, &pressureScale);
    expectPiecesHoldTheTimeDirectory(serial, parallel);
    expectFunctionObjectsAgree(serial, parallel, L0, pressureScale, 1e-9);
}

} // namespace

TEST(RegressionParallel, hydrostaticOnOneAndTwoRanksAgree)
{
    if (!haveMpirun()) GTEST_SKIP() << "no mpirun";
    // L0 = 0.02 m, 0.002 s steps: 100 steps to 0.2 s, written every 0.02 s
    fs::path cases[2];
    for (int k = 0; k < 2; ++k)
    {
        cases[k] = test::coarseHydrostatic(
            k == 0 ? "parallel-hydrostatic-1" : "parallel-hydrostatic-2", "0.2");
        test::setEntry(cases[k] / "system" / "controlDict", "writeInterval", "0.02");
        useBoomerAMGConverged(cases[k]);
    }
    expectOneAndTwoRanksAgree(cases[0], cases[1], 0.02);
    expectParaMPSStatesAgree(cases[0], cases[1]);
}

TEST(RegressionParallel, aRollingTankOnOneAndTwoRanksAgree)
{
    if (!haveMpirun()) GTEST_SKIP() << "no mpirun";
    // the coarse hydrostatic tank rolling 5 degrees about the middle of its floor (period
    // 0.8 s): its walls cross the cut between the ranks and carry their velocity into the PPE,
    // and the force on them is summed over pairs on both ranks; 100 steps to 0.2 s, written
    // every 0.02 s
    fs::path cases[2];
    for (int k = 0; k < 2; ++k)
    {
        cases[k] = test::coarseHydrostatic(k == 0 ? "parallel-roll-1" : "parallel-roll-2", "0.2");
        test::setEntry(cases[k] / "system" / "controlDict", "writeInterval", "0.02");
        useBoomerAMGConverged(cases[k]);
        std::ofstream(cases[k] / "constant" / "motionProperties")
            << "FoamFile { version 2.0; format ascii; class dictionary; object motionProperties; }\n"
               "tank\n{\n    regions (tank);\n    solidBodyMotionFunction oscillatingRotatingMotion;\n"
               "    oscillatingRotatingMotionCoeffs { origin (0.25 0 0); amplitude (0 0 5); "
               "omega 7.853981633974483; }\n}\n";
        // and the force on the tank, whose walls are on both ranks
        const fs::path control = cases[k] / "system" / "controlDict";
        std::string text = test::readText(control);
        text.insert(text.find("functions\n{\n") + 12,
                    "    tankForce { type forces; regions (tank); CofR (0.25 0 0); }\n");
        std::ofstream(control) << text;
    }
    expectOneAndTwoRanksAgree(cases[0], cases[1], 0.02);
    // the force is there to compare: the water's weight on the floor, within 5 %
    const auto force = test::readProbes(cases[1] / "postProcessing" / "tankForce" / "0" / "force.dat");
    EXPECT_NEAR(force.values.back()[1] / -(1000 * 9.81 * 0.5 * 0.5), 1, 0.05);
}

TEST(RegressionParallel, damBreakOnOneAndTwoRanksAgree)
{
    if (!haveMpirun()) GTEST_SKIP() << "no mpirun";
    // the coarse Zhou case: L0 = 0.02 m, the tutorial's 0.0005 s steps: 100 steps to 0.05 s
    const fs::path serial = coarseDamBreak("parallel-damBreak-1", "0.05", "0.01");
    const fs::path parallel = coarseDamBreak("parallel-damBreak-2", "0.05", "0.01");
    addAcrossTheCut(serial / "system" / "controlDict");
    addAcrossTheCut(parallel / "system" / "controlDict");
    expectOneAndTwoRanksAgree(serial, parallel, 0.02);
}

TEST(RegressionParallel, weaklyCompressibleDamBreakOnOneAndTwoRanksAgree)
{
    if (!haveMpirun()) GTEST_SKIP() << "no mpirun";
    // the coarse Zhou case with the explicit scheme (5 substeps a step, the halo refreshed in
    // each): 100 steps to 0.05 s
    fs::path cases[2];
    for (int k = 0; k < 2; ++k)
    {
        cases[k] = coarseDamBreak(k == 0 ? "parallel-wc-1" : "parallel-wc-2", "0.05", "0.01");
        fs::copy_file(cases[k] / "system" / "mpsSolution.weaklyCompressible",
                      cases[k] / "system" / "mpsSolution", fs::copy_options::overwrite_existing);
        addAcrossTheCut(cases[k] / "system" / "controlDict");
    }
    expectOneAndTwoRanksAgree(cases[0], cases[1], 0.02);
    EXPECT_TRUE(io::readTimeDirectory(cases[1], "0.05").hasDensity());
}

TEST(RegressionParallel, damBreak3DOnOneAndTwoRanksAgree)
{
    if (!haveMpirun()) GTEST_SKIP() << "no mpirun";
    // the coarse 3-D dam break with the box (L0 = 0.05 m, 5 500 fluid particles), cut in two
    // along x by the tutorial's decomposeParDict: 30 steps to 0.1 s, written every 0.05 s
    fs::path cases[2];
    for (int k = 0; k < 2; ++k)
    {
        cases[k] = test::coarseDamBreak3D(
            k == 0 ? "parallel-damBreak3D-1" : "parallel-damBreak3D-2", "0.1", "0.05");
        useBoomerAMGConverged(cases[k]);
    }
    expectOneAndTwoRanksAgree(cases[0], cases[1], 0.05);
}

TEST(RegressionParallel, restartOnAnotherRankCountContinuesTheSerialRun)
{
    if (!haveMpirun()) GTEST_SKIP() << "no mpirun";
    // the coarse Zhou case to 0.03 s (60 steps, written every 0.01 s): straight on one rank;
    // on one rank to 0.01 s and on two from there; on two to 0.01 s and on one from there.
    // Each restart reads the time directory the other rank count wrote (the serial format)
    // and must give the straight run to the tolerance of 1 against 2 ranks.
    const fs::path straight = coarseDamBreak("parallel-restart-straight", "0.03", "0.01");
    const fs::path serialThenTwo = coarseDamBreak("parallel-restart-1to2", "0.03", "0.01");
    const fs::path twoThenSerial = coarseDamBreak("parallel-restart-2to1", "0.03", "0.01");
    const test::CaseRun twoRanks = [](const fs::path& caseDir) {
        return runParallel(caseDir, 2, "mpsFoam.parallel");
    };
    ASSERT_EQ(test::runApplication(straight, "createParticles"), 0);
    ASSERT_EQ(test::serialRun(straight).status, 0);
    test::runWithRestart(serialThenTwo, "0.01", "0.03", test::serialRun, twoRanks);
    test::runWithRestart(twoThenSerial, "0.01", "0.03", twoRanks, test::serialRun);
    if (HasFatalFailure()) return;

    for (const fs::path& restarted : {serialThenTwo, twoThenSerial})
    {
        SCOPED_TRACE(restarted.filename().string());
        expectAgreeAtEveryWrite(straight, restarted, 0.02);
        // the VTK series goes on in the other form: .vtp from one rank, .pvtp from two
        const auto entries = series(restarted);
        ASSERT_EQ(entries.size(), 4u);
        for (std::size_t k = 0; k < entries.size(); ++k)
        {
            const bool onTwoRanks = (restarted == serialThenTwo) == (k >= 2);
            EXPECT_TRUE(entries[k].second.ends_with(onTwoRanks ? ".pvtp" : ".vtp"))
                << entries[k].first << " " << entries[k].second;
        }
    }
}

TEST(RegressionParallel, killedAndRestartedRunReproducesTheUninterruptedOne)
{
    if (!haveMpirun()) GTEST_SKIP() << "no mpirun";
    // -np 2 to 0.3 s (150 steps, written every 0.1 s), straight and killed: every rank and
    // mpirun get SIGKILL once 0.1 is written (written whole: a time directory appears by
    // rename), and the run is restarted from its latest time
    fs::path cases[2];
    for (int k = 0; k < 2; ++k)
    {
        cases[k] = test::coarseHydrostatic(k == 0 ? "parallel-straight" : "parallel-killed", "0.3");
        useBoomerAMG(cases[k]);
        ASSERT_EQ(test::runApplication(cases[k], "createParticles"), 0);
    }
    const auto straight = runParallel(cases[0], 2, "mpsFoam");
    ASSERT_EQ(straight.status, 0) << straight.output;

    // the run to be killed is given no end within reach, so that on an idle machine it cannot
    // finish before the kill lands; the restart runs it to 0.3 s
    const fs::path& killed = cases[1];
    test::setEntry(killed / "system" / "controlDict", "endTime", "100");
    const std::string mpirun =
        "OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np 2 " +
        std::string(MPS_BIN_DIR) + "/mpsFoam -case " + test::quoted(killed) + " -parallel";
    // the ranks are mpirun's children: killed by their ids, with mpirun
    const std::string killAfterFirstWrite =
        mpirun + " > " + test::quoted(killed / "log.killed") + " 2>&1 & pid=$!; " +
        "while [ ! -d " + test::quoted(killed / "0.1") + " ] && kill -0 $pid 2>/dev/null; " +
        "do sleep 0.02; done; kill -KILL $(pgrep -P $pid) $pid 2>/dev/null; " +
        "wait $pid; exit 0";
    test::runCommand(killAfterFirstWrite, killed / "log.kill");
    const auto left = io::Time::listTimes(killed).back();
    ASSERT_GE(left.value, 0.1);
    ASSERT_LT(left.value, 0.3) << "the kill came too late to test a restart";
    test::setEntry(killed / "system" / "controlDict", "endTime", "0.3");
    const auto restarted = runParallel(killed, 2, "mpsFoam");
    ASSERT_EQ(restarted.status, 0) << restarted.output;
    EXPECT_NE(restarted.output.find("Reading particles from time " + left.name), std::string::npos);

    // the uninterrupted run is cut anew at every write, as the restart cuts it: bit for bit
    const ParticleSet a = io::readTimeDirectory(cases[0], "0.3");
    const ParticleSet b = io::readTimeDirectory(killed, "0.3");
    const Difference d = compare(a, b);
    EXPECT_EQ(a.size(), b.size());
    EXPECT_EQ(d.missing, 0u);
    EXPECT_EQ(d.position, 0.0);
    EXPECT_EQ(d.velocity, 0.0);
    EXPECT_EQ(d.pressure, 0.0);
    EXPECT_EQ(io::readTimeState(cases[0], "0.3", 0).index,
              io::readTimeState(killed, "0.3", 0).index);
    std::cout << "killed at " << left.name << "\n";
}

TEST(RegressionParallel, badInputIsOneClearErrorAndExitStatusOne)
{
    if (!haveMpirun()) GTEST_SKIP() << "no mpirun";
    const fs::path caseDir = test::coarseHydrostatic("parallel-badInput", "0.01");
    useBoomerAMG(caseDir);
    ASSERT_EQ(test::runApplication(caseDir, "createParticles"), 0);
    const fs::path dict = caseDir / "system" / "decomposeParDict";
    const std::string text = test::readText(dict);
    auto expectError = [&](const std::string& what, const std::string& message)
    {
        const auto run = runParallel(caseDir, 2, "mpsFoam." + what);
        EXPECT_EQ(run.status, 1) << what << "\n" << run.output;
        EXPECT_NE(run.output.find(message), std::string::npos) << what << "\n" << run.output;
        EXPECT_EQ(run.output.find("Starting time loop"), std::string::npos) << what;
    };

    // a rank count that does not match
    test::setEntry(dict, "numberOfSubdomains", "3");
    test::setEntry(dict, "n", "(3 1 1)");
    expectError("ranks", "keyword numberOfSubdomains is 3 but the run has 2 ranks: run mpirun "
                         "-np 3 ... -parallel");
    // a decomposition that does not fit: n makes another number of subdomains
    std::ofstream(dict, std::ios::binary) << text;
    test::setEntry(dict, "n", "(2 2 1)");
    expectError("n", "keyword n (2 2 1) makes 4 subdomains, but numberOfSubdomains is 2");
    // an unknown method
    std::ofstream(dict, std::ios::binary) << text;
    test::setEntry(dict, "method", "scotch");
    expectError("method", "Unknown method 'scotch'");
    // no decomposeParDict (the analogue of a missing processor directory: the run is read
    // and written in the serial format, docs/parallel.md)
    fs::remove(dict);
    expectError("missing", "cannot find file \"system/decomposeParDict\"");
    // a pressure solver that solves on one rank only
    std::ofstream(dict, std::ios::binary) << text;
    test::setEntry(caseDir / "system" / "mpsSolution", "solver", "PCG");
    expectError("solver", "pressure solver PCG solves on one rank only; with -parallel use "
                          "solver BoomerAMG");

    // mpirun without -parallel: two serial copies would write the same files; each rank
    // stops before it starts MPI or reads the case
    const auto serialCopies = test::runCommand(
        "OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np 2 " +
            std::string(MPS_BIN_DIR) + "/mpsFoam -case " + test::quoted(caseDir),
        caseDir / "log.mpsFoam.withoutParallel");
    EXPECT_EQ(serialCopies.status, 1) << serialCopies.output;
    EXPECT_NE(serialCopies.output.find(
                  "--> FATAL ERROR: mpsFoam was started by mpirun on 2 ranks "
                  "(OMPI_COMM_WORLD_SIZE=2) without -parallel: each rank would run the whole "
                  "case and write the same files. Run mpirun -np N mpsFoam -parallel "
                  "(system/decomposeParDict), or mpsFoam without mpirun\n"),
              std::string::npos)
        << serialCopies.output;
    EXPECT_EQ(serialCopies.output.find("Create time"), std::string::npos);

    // no time directory to start from (with the serial format, the analogue of a missing
    // processor directory: every rank reads the case's own time directories)
    useBoomerAMG(caseDir);
    fs::remove_all(caseDir / "0");
    expectError("noTime", "to start from (startFrom latestTime); run createParticles first");
}

namespace {

/// A box of relative density 0.5 (0.18 x 0.08 m) floating half immersed in the coarse
/// hydrostatic tank, across the cut between the two ranks (x = 0.25 m): its load summed over
/// them; steps of 0.002 s to endTime, written every 0.02 s, on one rank and on two.
/// pairReactions: the box takes the fluid's pair reactions (the antisymmetric gradient).
void expectAFloatingBoxOnOneAndTwoRanksAgree(const std::string& name, bool pairReactions,
                                             const std::string& endTime)
{
    fs::path cases[2];
    for (int k = 0; k < 2; ++k)
    {
        cases[k] = test::coarseHydrostatic(name + (k == 0 ? "-1" : "-2"), endTime);
        test::selectVariant(cases[k], "enhanced");
        if (pairReactions) test::selectGradient(cases[k], "antisymmetric");
        test::setEntry(cases[k] / "system" / "controlDict", "writeInterval", "0.02");
        useBoomerAMGConverged(cases[k]);
        const fs::path dict = cases[k] / "system" / "createParticlesDict";
        std::string text = test::readText(dict);
        text.insert(text.find("    tank\n"), "    box { type solidBox; min (0.16 0.46 0); "
                                              "max (0.34 0.54 0); wallLayers 1; }\n");
        std::ofstream(dict) << text;
        std::ofstream(cases[k] / "constant" / "motionProperties")
            << "FoamFile { version 2.0; format ascii; class dictionary; object motionProperties; }\n"
               "box { regions (box); sixDoFRigidBodyMotionCoeffs { rho 500; "
               "accelerationRelaxation 0.1; report on; "
            << (pairReactions ? "fluidLoad pairReactions; " : "") << "} }\n";
    }
    expectOneAndTwoRanksAgree(cases[0], cases[1], 0.02);
    // the box did move (its particles are among those compared)
    const std::string log = test::readText(cases[1] / "log.mpsFoam");
    EXPECT_NE(log.find("Floating body box"), std::string::npos);
}

} // namespace

TEST(RegressionParallel, aFloatingBoxOnOneAndTwoRanksAgree)
{
    if (!haveMpirun()) GTEST_SKIP() << "no mpirun";
    expectAFloatingBoxOnOneAndTwoRanksAgree("parallel-float", false, "0.2");
}

TEST(RegressionParallel, aFloatingBoxTakingThePairReactionsOnOneAndTwoRanksAgree)
{
    if (!haveMpirun()) GTEST_SKIP() << "no mpirun";
    // to 0.1 s: the antisymmetric gradient's pressure noise (the largest pressure 5345 to
    // 6412 Pa by 0.14 s, where eq. 9's stays at 5340) amplifies the two runs' different
    // rounding about tenfold every 0.02 s from 0.06 s, with the box taking either load (its
    // particles 3.4e-13 m apart at 0.1 s, 5e-11 m at 0.16 s)
    expectAFloatingBoxOnOneAndTwoRanksAgree("parallel-float-pairs", true, "0.1");
}
