// createParticlesBenchmark: createParticles' regions from a surface file at about a million
// particles, 3-D. The surface is a sphere of radius 0.5 m triangulated into `triangles`
// facets, written as a binary STL (what a user's CAD export is); L0 = 0.00806 m puts 1.0e6
// lattice sites inside it. Prints the particles made, the wall time, particles per second
// and peak memory, for each role:
//     surfaceFluid  water filling the sphere (one ray per lattice row)
//     surfaceSolid  a solid sphere (the rows, and the distance to the surface of every
//                   inside site, for its wall layer)
//     surfaceWall   the sphere as a container: its three-layer shell outside (the rows and
//                   the distance of every outside site of the bounding box)
//     build/bin/createParticlesBenchmark [--benchmark_filter=Fluid]
// The time is generateParticles' (read, checks, lattice, overlaps), not the writing of 0/.

#include "generation/ParticleGenerator.hpp"
#include "io/Dictionary.hpp"

#include <benchmark/benchmark.h>

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <sys/resource.h>

namespace fs = std::filesystem;
using namespace mps;

namespace {

constexpr scalar radius = 0.5;

/// A latitude-longitude sphere of 2 n (n - 1) triangles about (0.5 0.5 0.5), facing out.
void writeSphere(const fs::path& file, int n)
{
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    const scalar pi = std::numbers::pi;
    auto point = [&](int i, int j) {  // i: latitude 0..n, j: longitude 0..2n-1
        const scalar theta = pi * i / n, phi = pi * (j % (2 * n)) / n;
        return points->InsertNextPoint(0.5 + radius * std::sin(theta) * std::cos(phi),
                                       0.5 + radius * std::sin(theta) * std::sin(phi),
                                       0.5 + radius * std::cos(theta));
    };
    std::vector<std::vector<vtkIdType>> id(n + 1);
    id[0] = {point(0, 0)};
    id[n] = {point(n, 0)};
    for (int i = 1; i < n; ++i)
        for (int j = 0; j < 2 * n; ++j) id[i].push_back(point(i, j));
    auto at = [&](int i, int j) { return i == 0 || i == n ? id[i][0] : id[i][j % (2 * n)]; };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 2 * n; ++j)
        {
            const vtkIdType a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (i != n - 1)
            {
                const vtkIdType t[3] = {a, b, c};
                cells->InsertNextCell(3, t);
            }
            if (i != 0)
            {
                const vtkIdType t[3] = {a, c, d};
                cells->InsertNextCell(3, t);
            }
        }
    auto surface = vtkSmartPointer<vtkPolyData>::New();
    surface->SetPoints(points);
    surface->SetPolys(cells);
    auto writer = vtkSmartPointer<vtkSTLWriter>::New();
    writer->SetInputData(surface);
    writer->SetFileName(file.c_str());
    writer->SetFileTypeToBinary();
    writer->Write();
}

void run(benchmark::State& state, const std::string& region, const Vector& water)
{
    const fs::path dir = fs::temp_directory_path() / "createParticlesBenchmark";
    fs::create_directories(dir / "constant" / "triSurface");
    fs::create_directories(dir / "system");
    const int n = static_cast<int>(state.range(0));
    writeSphere(dir / "constant" / "triSurface" / "sphere.stl", n);
    const scalar L0 = std::cbrt(4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3) / 1e6);
    // a little water (beside the sphere, or inside the container) for the roles that make none
    std::ostringstream text;
    text << "regions { water { type sphere; role fluid; centre (" << water.transpose()
         << "); radius 0.05; }\n" << region << " }\n";
    const io::Dictionary dict = io::Dictionary::parse(
        text.str(), (dir / "system" / "createParticlesDict").string(), "system/createParticlesDict");
    std::ostringstream log;
    ParticleSet particles;
    for (auto _ : state)
    {
        const auto start = std::chrono::steady_clock::now();
        particles = generation::generateParticles(dict, L0, 3, 1000, Vector(0, 0, -9.81), log);
        state.SetIterationTime(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    state.counters["triangles"] = 2.0 * n * (n - 1);
    state.counters["particles"] = static_cast<double>(particles.size());
    state.counters["fluid"] = static_cast<double>(particles.count(ParticleType::fluid));
    state.counters["wall"] = static_cast<double>(particles.count(ParticleType::wall));
    state.counters["dummy"] = static_cast<double>(particles.count(ParticleType::dummy));
    state.counters["particles/s"] = benchmark::Counter(static_cast<double>(particles.size()),
                                                       benchmark::Counter::kIsIterationInvariantRate);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    state.counters["peakMB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
    fs::remove_all(dir);
}

void Fluid(benchmark::State& state)
{
    run(state, "sphere { type surfaceFluid; file sphere.stl; }", Vector(1.5, 0.5, 0.5));
}

void Solid(benchmark::State& state)
{
    run(state, "sphere { type surfaceSolid; file sphere.stl; wallLayers 1; }", Vector(1.5, 0.5, 0.5));
}

void Wall(benchmark::State& state)
{
    run(state, "sphere { type surfaceWall; file sphere.stl; }", Vector(0.5, 0.5, 0.5));
}

} // namespace

// the sphere's latitude count: 50 x 100 (9800 triangles) and 200 x 400 (159200)
BENCHMARK(Fluid)->Arg(50)->Arg(200)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(Solid)->Arg(50)->Arg(200)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(Wall)->Arg(50)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
