// mpsBenchmark: the Zhou et al. 1999 dam break (tutorials/damBreak, improved MPS) at several
// spacings, a fixed number of steps from a developed state; prints particles, wall time,
// particle-steps per second, time per phase, PPE iterations per step, the time of one
// output (fields and VTK), threads and peak memory.
//     build/bin/mpsBenchmark                       the table of benchmarks/results.md
//     build/bin/mpsBenchmark --benchmark_filter=Solvers   the PPE solver comparison
//     build/bin/mpsBenchmark --benchmark_filter=BoomerAMG BoomerAMG-PCG at the three spacings
//     build/bin/mpsBenchmark --benchmark_filter=DamBreak3D  the 3-D dam break with a box
//                                                  (tutorials/damBreak3D, its enhanced preset)
//                                                  at L0 = 0.55/20 m, PCG and BoomerAMG
//     build/bin/mpsBenchmark --benchmark_filter=MovingWalls  tutorials/sloshing at its own
//                                                  spacing, the tank fixed and rolling: the
//                                                  moving walls' share, per phase
//     build/bin/mpsBenchmark --benchmark_filter=FloatingBodies  tutorials/floatingCylinder and
//                                                  damBreakCubes at their own spacing: the
//                                                  floating bodies' share, per phase
//     build/bin/mpsBenchmark --benchmark_filter=WeaklyCompressible  the Zhou case with
//                                                  system/mpsSolution.weaklyCompressible at two
//                                                  spacings: per phase, per step and per substep
// Environment: MPS_BENCH_STEPS (measured steps, default 50), MPS_BENCH_WARMUP (default 200),
// MPS_BENCH_BOOMERAMG_COEFFS (entries of BoomerAMGCoeffs, e.g. "setupInterval 4;"),
// MPS_BENCH_SOLUTION (entries appended to system/mpsSolution, e.g. "neighbourSkin 0.3;").

#include "generation/ParticleGenerator.hpp"
#include "generation/ParticleRegions.hpp"
#include "io/Case.hpp"
#include "io/TimeDirectory.hpp"
#include "io/VTKWriter.hpp"
#include "pressure/BoomerAMGSolver.hpp"
#include "pressure/CholmodSolver.hpp"
#include "solver/Solver.hpp"
#include "solver/WeaklyCompressibleJandaghianShakibaeinia2020.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <sys/resource.h>

#include <omp.h>

namespace fs = std::filesystem;
using namespace mps;

namespace {

int fromEnvironment(const char* name, int value)
{
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : value;
}

void replaceEntry(const fs::path& file, const std::string& keyword, const std::string& value)
{
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    std::smatch m;
    if (std::regex_search(text, m, std::regex("\\n\\s*" + keyword + "\\s+([^;\\n]*);")))
        text.replace(static_cast<std::size_t>(m.position(1)), static_cast<std::size_t>(m.length(1)),
                     value);
    std::ofstream(file) << text;
}

/// Insert text on a line of its own after the line of keyword's entry.
void insertAfterEntry(const fs::path& file, const std::string& keyword, const std::string& text)
{
    std::ifstream in(file);
    std::string content((std::istreambuf_iterator<char>(in)), {});
    std::smatch m;
    if (std::regex_search(content, m, std::regex("\\n\\s*" + keyword + "\\s+[^;\\n]*;[^\\n]*")))
        content.insert(static_cast<std::size_t>(m.position(0) + m.length(0)), "\n    " + text);
    std::ofstream(file) << content;
}

/// A copy of tutorials/<tutorial> at spacing L0 with the given pressure solver (empty: the
/// tutorial's own) and, if solution is given, its system/<solution> as system/mpsSolution.
fs::path prepareCase(const std::string& tutorial, scalar L0, const std::string& solver,
                     const std::string& preconditioner, const std::string& solution)
{
    std::ostringstream name;
    name << "mpsBenchmark-" << tutorial << "-" << L0 << "-" << solver << preconditioner;
    const fs::path dir = fs::temp_directory_path() / name.str();
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const char* d : {"constant", "system"})
        fs::copy(fs::path(MPS_SOURCE_DIR) / "tutorials" / tutorial / d, dir / d,
                 fs::copy_options::recursive);
    if (!solution.empty())
        fs::copy_file(dir / "system" / solution, dir / "system" / "mpsSolution",
                      fs::copy_options::overwrite_existing);
    std::ostringstream l;
    l << L0;
    replaceEntry(dir / "constant" / "particleProperties", "L0", l.str());
    if (!solver.empty())
    {
        replaceEntry(dir / "system" / "mpsSolution", "solver", solver);
        replaceEntry(dir / "system" / "mpsSolution", "preconditioner", preconditioner);
    }
    const char* coeffs = std::getenv("MPS_BENCH_BOOMERAMG_COEFFS");
    if (coeffs && solver == "BoomerAMG")
        insertAfterEntry(dir / "system" / "mpsSolution", "solver",
                         std::string("BoomerAMGCoeffs { ") + coeffs + " }");
    if (const char* entries = std::getenv("MPS_BENCH_SOLUTION"))
        std::ofstream(dir / "system" / "mpsSolution", std::ios::app) << entries << "\n";
    return dir;
}

/// The 2-D case: tutorials/damBreak, its L0 and step scaled from the paper's.
struct Setup
{
    std::string tutorial = "damBreak";
    int dimension = 2;
    scalar referenceL0 = 0.01, referenceDt = 0.0005; ///< dt = referenceDt L0/referenceL0
    bool moving = true; ///< keep constant/motionProperties (false: the walls stand still)
    std::string solution; ///< a file of system/ to use as system/mpsSolution (empty: its own)
};

void runDamBreak(benchmark::State& state, scalar L0, const std::string& solver,
                 const std::string& preconditioner, const Setup& setup = {})
{
    const int warmup = fromEnvironment("MPS_BENCH_WARMUP", 200);
    const int steps = fromEnvironment("MPS_BENCH_STEPS", 50);
    const fs::path dir = prepareCase(setup.tutorial, L0, solver, preconditioner, setup.solution);
    const io::Case caseDir(dir);

    std::ostringstream quiet;
    auto* coutBuffer = std::cout.rdbuf(quiet.rdbuf());
    const auto properties = solver::readPhysicalProperties(caseDir);
    std::vector<generation::ParticleRegion> regions;
    ParticleSet particles = generation::generateParticles(
        caseDir.readDict("system/createParticlesDict"), L0, setup.dimension, properties.rho,
        properties.g, quiet, dir / "constant" / "triSurface", &regions);
    // what createParticles leaves for moving walls: the regions' ids and the 0 directory
    generation::writeParticleRegions(caseDir, regions);
    io::writeTimeDirectory(dir, "0", particles, {}, io::WriteFormat::binary, 17);
    if (!setup.moving) fs::remove(dir / "constant" / "motionProperties");
    solver::Solver mps(caseDir, std::move(particles));
    // 2-D: the paper's step at L0 = 0.01 m, scaled with L0 to keep the Courant number; 3-D:
    // the tutorial's first step, 0.001 s at L0 = 0.0275 m
    const scalar dt = setup.referenceDt * L0 / setup.referenceL0;
    label timeIndex = 0;
    for (int k = 0; k < warmup; ++k) mps.step(dt, ++timeIndex);
    std::cout.rdbuf(coutBuffer);

    const solver::PhaseTimer before = mps.timer();
    label iterations = 0;
    double wall = 0;
    for (auto _ : state)
    {
        const auto start = std::chrono::steady_clock::now();
        for (int k = 0; k < steps; ++k)
        {
            mps.step(dt, ++timeIndex);
            if (const auto* solve = mps.lastSolve()) iterations += solve->iterations;
        }
        wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        state.SetIterationTime(wall);
    }
    const auto n = static_cast<double>(mps.particles().size());
    state.counters["particles"] = n;
    state.counters["fluid"] = static_cast<double>(mps.particles().count(ParticleType::fluid));
    state.counters["steps"] = steps;
    state.counters["particleSteps/s"] = n * steps / wall;
    state.counters["ms/step"] = 1e3 * wall / steps;
    state.counters["PPEiter/step"] = static_cast<double>(iterations) / steps;
    using WeaklyCompressible = solver::WeaklyCompressibleJandaghianShakibaeinia2020;
    if (const auto* wc = dynamic_cast<const WeaklyCompressible*>(&mps.pressureScheme()))
    {
        const auto substeps = static_cast<double>(wc->substeps(dt));
        state.counters["substeps/step"] = substeps;
        state.counters["ms/substep"] = 1e3 * wall / steps / substeps;
    }
    for (const auto& [phase, seconds] : mps.timer().phases())
        state.counters["ms " + phase] = 1e3 * (seconds - before.seconds(phase)) / steps;
    if (const auto* cholmod = dynamic_cast<const pressure::CholmodSolver*>(mps.linearSolver()))
        state.counters["symbolicReuse"] =
            static_cast<double>(cholmod->symbolicReuses()) / static_cast<double>(cholmod->solves());
    if (const auto* amg = dynamic_cast<const pressure::BoomerAMGSolver*>(mps.linearSolver()))
    {
        state.counters["AMG setups/solve"] =
            static_cast<double>(amg->setups()) / static_cast<double>(amg->solves());
        state.counters["% solve in AMG setup"] = 100 * amg->setupSeconds() / amg->seconds();
        state.SetLabel(amg->controls().mode + " " + amg->controls().coarsening + " " +
                       amg->controls().smoother + " setupInterval " +
                       std::to_string(amg->controls().setupInterval));
    }
    // output: one time directory (binary, as the tutorial writes) and one VTK file
    {
        const auto start = std::chrono::steady_clock::now();
        io::writeTimeDirectory(dir, "benchmark", mps.particles(), {1, timeIndex, dt},
                               io::WriteFormat::binary, 8);
        io::VTKWriter(dir, 0).write(mps.particles(), 1, timeIndex);
        state.counters["ms output (one write)"] =
            1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    state.counters["threads"] = omp_get_max_threads();
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    state.counters["peakMB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
    fs::remove_all(dir);
}

void DamBreak(benchmark::State& state)
{
    const scalar L0 = 1e-4 * static_cast<scalar>(state.range(0));
    runDamBreak(state, L0, "", "");
}

void Solvers(benchmark::State& state)
{
    static const char* names[][2] = {
        {"PCG", "DIC"}, {"PCG", "diagonal"}, {"CHOLMOD", "DIC"}, {"BoomerAMG", "diagonal"}};
    state.SetLabel(std::string(names[state.range(0)][0]) + " " +
                   (state.range(0) >= 2 ? "" : names[state.range(0)][1]));
    const scalar L0 = 1e-4 * static_cast<scalar>(state.range(1));
    runDamBreak(state, L0, names[state.range(0)][0], names[state.range(0)][1]);
}

void BoomerAMG(benchmark::State& state)
{
    const scalar L0 = 1e-4 * static_cast<scalar>(state.range(0));
    runDamBreak(state, L0, "BoomerAMG", "diagonal");
}

/// tutorials/damBreak3D at its own L0 = 0.55/20 m (the tank and the water on one lattice as
/// its createParticlesDict has them), with PCG (diagonal) and BoomerAMG.
void DamBreak3D(benchmark::State& state)
{
    static const char* names[][2] = {{"PCG", "diagonal"}, {"BoomerAMG", "diagonal"}};
    state.SetLabel(names[state.range(0)][0]);
    runDamBreak(state, 0.0275, names[state.range(0)][0], names[state.range(0)][1],
                Setup{"damBreak3D", 3, 0.0275, 0.001, true, ""});
}

/// tutorials/sloshing at its own spacing and first step, the tank fixed (0) and rolling (1).
void MovingWalls(benchmark::State& state)
{
    const fs::path tutorial = fs::path(MPS_SOURCE_DIR) / "tutorials" / "sloshing";
    if (!fs::exists(tutorial / "constant" / "motionProperties"))
    {
        state.SkipWithError("no tutorials/sloshing with constant/motionProperties");
        return;
    }
    const io::Case source(tutorial);
    const scalar L0 = source.readDict("constant/particleProperties").get<scalar>("L0");
    const scalar dt = source.readDict("system/controlDict").get<scalar>("deltaT");
    const bool moving = state.range(0) == 1;
    state.SetLabel(moving ? "rolling tank" : "fixed tank");
    runDamBreak(state, L0, "", "", Setup{"sloshing", 2, L0, dt, moving, ""});
}

/// A tutorial with floating bodies at its own spacing and first step: the bodies' share of the
/// step (the phase "floating bodies": their load, kicks, substeps and contacts; "moving walls":
/// placing their particles).
void FloatingBodies(benchmark::State& state)
{
    static const char* tutorials[] = {"floatingCylinder", "damBreakCubes"};
    const std::string name = tutorials[state.range(0)];
    const fs::path tutorial = fs::path(MPS_SOURCE_DIR) / "tutorials" / name;
    if (!fs::exists(tutorial / "constant" / "motionProperties"))
    {
        state.SkipWithError(("no tutorials/" + name + " with constant/motionProperties").c_str());
        return;
    }
    const io::Case source(tutorial);
    const io::Dictionary particleProperties = source.readDict("constant/particleProperties");
    const scalar L0 = particleProperties.get<scalar>("L0");
    const int dimension = particleProperties.get<int>("dimension");
    const scalar dt = source.readDict("system/controlDict").get<scalar>("deltaT");
    state.SetLabel(name);
    runDamBreak(state, L0, "", "", Setup{name, dimension, L0, dt, true, ""});
}

/// The Zhou case with the tutorial's weakly compressible file (its substeps at courant 0.3 of
/// L0/c0 under the paper's step, scaled with L0).
void WeaklyCompressible(benchmark::State& state)
{
    const scalar L0 = 1e-4 * static_cast<scalar>(state.range(0));
    Setup setup;
    setup.solution = "mpsSolution.weaklyCompressible";
    runDamBreak(state, L0, "", "", setup);
}

} // namespace

// spacing in units of 0.1 mm: 0.01, 0.005, 0.0025 m
BENCHMARK(DamBreak)->Arg(100)->Arg(50)->Arg(25)->Iterations(1)->UseManualTime()
    ->Unit(benchmark::kSecond);
// every pressure solver (PCG DIC, PCG diagonal, CHOLMOD, BoomerAMG) at every spacing
BENCHMARK(Solvers)->ArgsProduct({{0, 1, 2, 3}, {100, 50, 25}})->Iterations(1)->UseManualTime()
    ->Unit(benchmark::kSecond);
BENCHMARK(BoomerAMG)->Arg(100)->Arg(50)->Arg(25)->Iterations(1)->UseManualTime()
    ->Unit(benchmark::kSecond);
BENCHMARK(DamBreak3D)->DenseRange(0, 1)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(MovingWalls)->DenseRange(0, 1)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(FloatingBodies)->DenseRange(0, 1)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(WeaklyCompressible)->Arg(100)->Arg(50)->Iterations(1)->UseManualTime()
    ->Unit(benchmark::kSecond);
// a coarse, quick case for the smoke test
BENCHMARK(DamBreak)->Name("Smoke")->Arg(400)->Iterations(1)->UseManualTime();

BENCHMARK_MAIN();
