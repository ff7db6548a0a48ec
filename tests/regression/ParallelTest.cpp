// mpsFoam -parallel under mpirun -np 2 (docs/parallel.md), seconds each, skipped where there
// is no mpirun:
//   the coarse hydrostatic tank and the coarse Zhou dam break over their first 100 steps on
//   one rank (serial, BoomerAMG) and on two: the same particles at every write, fields equal
//   to 1e-9 (the pressure solved to 1e-11, so that what differs is the decomposition's, not
//   the solver's own error, which is of the order of its tolerance); the function objects'
//   rows (postProcessing/), which two ranks reduce from their partial results, the serial
//   rows within the same tolerance;
//   a -np 2 run killed (SIGKILL, every rank) and restarted gives the uninterrupted one bit for
//   bit (the run is cut anew at every write, as a restart cuts it);
//   bad input: each a clear error and exit status 1.

#include "CaseRunner.hpp"
#include "io/FieldIO.hpp"
#include "io/Time.hpp"
#include "io/TimeDirectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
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
    }
    return d;
}

label count(const ParticleSet& p, ParticleType t)
{
    return static_cast<label>(std::count(p.type.begin(), p.type.end(), t));
}

/// Run serial on one rank (no -parallel) and parallel, a copy of it, on two; compare every
/// written time: |p_1 - p_2| <= tol max|p|, |r_1 - r_2| <= tol L0 with tol = 1e-9. Both solve
/// the PPE to a relative residual of 1e-11 (pressureSolverTolerance): solved to the comparison
/// tolerance itself, the two solutions differ by the solver's own error, which is of the order
/// of its tolerance (the dam break solved to 1e-9 differed by 1.09e-9 of max p at one write,
/// solved to 1e-5 by 1.2e-5) and would hide a decomposition error of that size. Then the
/// function objects' rows, by expectFunctionObjectsAgree with the same tolerance.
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
    enum Quantity { pressure, velocity, length, count } quantity;
    int digits;
};
const std::map<std::string, OutputKind> outputKinds{
    {"p", {OutputKind::pressure, 8}},                 // probes, pressureSensor
    {"U", {OutputKind::velocity, 8}},                 // probes
    {"waterHeight.dat", {OutputKind::length, 10}},    // waterHeight
    {"surgeFront.dat", {OutputKind::length, 10}},     // surgeFront
    {"freeSurfaceStatistics.dat", {OutputKind::count, 10}},
};

/// Every file under serial's postProcessing/ has its twin under parallel's, with the same
/// header and times, row for row, and values within the fields' tolerance (tol = 1e-9):
/// pressures within tol max|p| (pressureScale: the largest |p| of the serial fields written),
/// lengths (water heights, surge front) within tol L0, velocities within tol of the file's
/// largest component, counts (freeSurfaceStatistics) equal; plus one unit in the last digit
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

void expectOneAndTwoRanksAgree(const fs::path& serial, const fs::path& parallel, scalar L0)
{
    const scalar tolerance = 1e-9;
    const scalar pressureTolerance = tolerance, positionTolerance = tolerance;
    ASSERT_EQ(test::runApplication(serial, "createParticles"), 0);
    ASSERT_EQ(test::runApplication(serial, "mpsFoam", "", "OMP_NUM_THREADS=1"), 0);
    ASSERT_EQ(test::runApplication(parallel, "createParticles"), 0);
    const auto run = runParallel(parallel, 2, "mpsFoam");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("Particles per rank:"), std::string::npos);

    const auto times = io::Time::listTimes(serial);
    const auto parallelTimes = io::Time::listTimes(parallel);
    ASSERT_EQ(times.size(), parallelTimes.size());
    ASSERT_GE(times.size(), 3u);
    scalar pressureScale = 0;
    for (std::size_t k = 0; k < times.size(); ++k)
    {
        ASSERT_EQ(times[k].name, parallelTimes[k].name);
        const ParticleSet a = io::readTimeDirectory(serial, times[k].name);
        const ParticleSet b = io::readTimeDirectory(parallel, times[k].name);
        EXPECT_EQ(a.size(), b.size()) << "t = " << times[k].name;
        EXPECT_EQ(count(a, ParticleType::fluid), count(b, ParticleType::fluid))
            << "t = " << times[k].name;
        const Difference d = compare(a, b);
        EXPECT_EQ(d.missing, 0u) << "t = " << times[k].name;
        EXPECT_LE(d.pressure, pressureTolerance * d.pressureScale)
            << "t = " << times[k].name << ": max |p| " << d.pressureScale;
        EXPECT_LE(d.position, positionTolerance * L0) << "t = " << times[k].name;
        std::cout << "t = " << times[k].name << ": max |dp| " << d.pressure << " Pa of "
                  << d.pressureScale << ", max |dr| " << d.position << " m, max |dv| " << d.velocity
                  << " m/s\n";
        pressureScale = std::max(pressureScale, d.pressureScale);
    }
    expectFunctionObjectsAgree(serial, parallel, L0, pressureScale, tolerance);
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
}

TEST(RegressionParallel, damBreakOnOneAndTwoRanksAgree)
{
    if (!haveMpirun()) GTEST_SKIP() << "no mpirun";
    // the coarse Zhou case: L0 = 0.02 m, the tutorial's 0.0005 s steps: 100 steps to 0.05 s
    fs::path cases[2];
    for (int k = 0; k < 2; ++k)
    {
        cases[k] =
            test::copyTutorial("damBreak", k == 0 ? "parallel-damBreak-1" : "parallel-damBreak-2");
        test::setEntry(cases[k] / "constant" / "particleProperties", "L0", "0.02");
        test::setEntry(cases[k] / "system" / "controlDict", "endTime", "0.05");
        test::setEntry(cases[k] / "system" / "controlDict", "writeInterval", "0.01");
        addAcrossTheCut(cases[k] / "system" / "controlDict");
        useBoomerAMGConverged(cases[k]);
    }
    expectOneAndTwoRanksAgree(cases[0], cases[1], 0.02);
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
}
