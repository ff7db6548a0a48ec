// The Solver's step on small cases: free fall (both position updates), a water column at rest
// in a tank, both also in 3-D, and the stable time step of eqs. (12)-(14).

#include "generation/ParticleGenerator.hpp"
#include "solver/PositionUpdate.hpp"
#include "solver/Solver.hpp"
#include "solver/TimeStepControl.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace mps;
namespace fs = std::filesystem;

namespace {

constexpr scalar L0 = 0.02, g = 9.81, rho = 1000, dt = 0.001;

void writeFile(const fs::path& path, const std::string& text)
{
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

/// A case directory with constant/ and system/ for L0 = 0.02 m, 2-D (gravity along -y) or 3-D
/// (along -z); schemes and solution are the bodies of system/mpsSchemes and system/mpsSolution.
io::Case makeCase(const std::string& name, const std::string& schemes,
                  const std::string& solution, int dimension = 2)
{
    const fs::path dir = fs::path(MPS_TEST_TMP) / "solver" / name;
    fs::remove_all(dir);
    writeFile(dir / "constant/transportProperties", "rho 1000; nu 1e-6;\n");
    writeFile(dir / "constant/g",
              dimension == 2 ? "value (0 -9.81 0);\n" : "value (0 0 -9.81);\n");
    writeFile(dir / "constant/particleProperties",
              "L0 0.02; dimension " + std::to_string(dimension) + ";\n");
    writeFile(dir / "system/mpsSchemes", schemes);
    writeFile(dir / "system/mpsSolution", solution);
    return io::Case(dir);
}

const std::string solution = R"(
pressure { solver CHOLMOD; }
freeSurface { model numberDensity; }
wallRepulsion { model none; }
)";

/// One fluid particle far from any other: it falls freely.
ParticleSet singleParticle()
{
    ParticleSet p;
    p.add(Vector(0, 1, 0), ParticleType::fluid, 0);
    return p;
}

} // namespace

TEST(Solver, aLoneParticleFallsFreelyWithTheCorrectedPositionUpdate)
{
    // v = g dt; r = r* + dt (v - v*) = r^n + g dt^2 (no pressure on a surface particle)
    solver::Solver s(makeCase("freeFallCorrected", "positionUpdate corrected;", solution),
                     singleParticle());
    s.step(dt, 1);
    EXPECT_DOUBLE_EQ(s.particles().velocity[0].y(), -g * dt);
    EXPECT_DOUBLE_EQ(s.particles().position[0].y(), 1 - g * dt * dt);
    EXPECT_EQ(s.particles().freeSurface[0], 1);
    EXPECT_EQ(s.particles().pressure[0], 0);
}

TEST(Solver, aLoneParticleFallsFreelyWithTheTrapezoidalPositionUpdate)
{
    // eq. (6) as printed: r = r^n + dt/2 (v^n + v^{n+1}) = r^n + g dt^2 / 2
    solver::Solver s(makeCase("freeFallTrapezoidal", "positionUpdate trapezoidal;", solution),
                     singleParticle());
    s.step(dt, 1);
    EXPECT_DOUBLE_EQ(s.particles().velocity[0].y(), -g * dt);
    EXPECT_DOUBLE_EQ(s.particles().position[0].y(), 1 - 0.5 * g * dt * dt);
}

TEST(PositionUpdate, bothFormsFromTheSameVelocities)
{
    ParticleSet p;
    p.add(Vector(1, 2, 0), ParticleType::fluid, 0);
    p.add(Vector(5, 5, 0), ParticleType::wall, 1);
    const vectorField rOld{Vector(0.9, 2, 0), Vector(5, 5, 0)};
    const vectorField vOld{Vector(1, 0, 0), Vector::Zero()};
    const vectorField vStar{Vector(2, 0, 0), Vector::Zero()};
    p.velocity[0] = Vector(1.5, 1, 0);
    const io::Dictionary none;

    ParticleSet corrected = p;
    solver::CorrectedPositions(none).update(corrected, rOld, vOld, vStar, 0.1);
    EXPECT_TRUE(corrected.position[0].isApprox(Vector(1 + 0.1 * -0.5, 2 + 0.1, 0)));
    ParticleSet trapezoidal = p;
    solver::TrapezoidalPositions(none).update(trapezoidal, rOld, vOld, vStar, 0.1);
    EXPECT_TRUE(trapezoidal.position[0].isApprox(Vector(0.9 + 0.05 * 2.5, 2 + 0.05, 0)));
    // walls do not move
    EXPECT_EQ(corrected.position[1], p.position[1]);
    EXPECT_EQ(trapezoidal.position[1], p.position[1]);
}

TEST(Solver, oneStepOfAColumnAtRestPushesAgainstGravityAndKeepsItsSymmetry)
{
    // water 0.2 m deep (10 x 10 particles) at rest in a tank with walls and dummies; negative
    // pressure kept, so that the first step's whole pressure field is seen (from a lattice the
    // row under the surface has n* < n0, so p < 0 there)
    const io::Dictionary regions = io::Dictionary::parse(R"(regions {
        water { type fluidBox; min (0 0 0); max (0.2 0.2 0); hydrostaticPressure yes; }
        tank  { type tank; min (0 0 0); max (0.2 0.3 0); openTop yes; }
    })", "createParticlesDict", "createParticlesDict");
    std::ostringstream log;
    ParticleSet particles = generation::generateParticles(regions, L0, 2, rho, Vector(0, -g, 0), log);
    const ParticleSet initial = particles;
    solver::Solver s(makeCase("columnAtRest", "",
                              "pressure { solver CHOLMOD; clampNegative no; }\n"
                              "freeSurface { model numberDensity; }\n"
                              "wallRepulsion { model none; }\n"),
                     std::move(particles));
    s.step(dt, 1);
    const ParticleSet& p = s.particles();
    ASSERT_EQ(p.count(ParticleType::fluid), 100);
    EXPECT_LT(s.lastSolve()->finalResidual, 1e-12);

    // the pressure rises with depth, so the fluid below the first rows falls slower than
    // freely; the surface particles keep p = 0; walls stay put
    std::map<long, std::map<long, std::size_t>> byColumn; // column -> row -> particle
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!p.isFluid(i))
        {
            EXPECT_EQ(p.position[i], initial.position[i]);
            continue;
        }
        byColumn[std::lround(initial.position[i].x() / L0 - 0.5)]
                [std::lround(initial.position[i].y() / L0 - 0.5)] = i;
        if (p.freeSurface[i]) { EXPECT_EQ(p.pressure[i], 0); }
    }
    ASSERT_EQ(byColumn.size(), 10u);
    for (const auto& [column, rows] : byColumn)
        for (long row = 0; row + 3 < 10; ++row)
        {
            const std::size_t below = rows.at(row), above = rows.at(row + 1);
            EXPECT_GT(p.pressure[below], p.pressure[above]) << "column " << column << " row " << row;
            EXPECT_GT(p.velocity[below].y(), -g * dt) << "column " << column << " row " << row;
        }
    // mirror symmetry about the tank's centre line x = 0.1 m
    for (long column = 0; column < 5; ++column)
        for (long row = 0; row < 10; ++row)
        {
            const std::size_t left = byColumn[column][row], right = byColumn[9 - column][row];
            EXPECT_NEAR(p.pressure[left], p.pressure[right], 1e-9 * std::abs(p.pressure[left]) + 1e-9);
            EXPECT_NEAR(p.velocity[left].x(), -p.velocity[right].x(), 1e-12);
            EXPECT_NEAR(p.velocity[left].y(), p.velocity[right].y(), 1e-12);
        }
}

TEST(Solver3D, aLoneParticleFallsFreelyAlongZWithEitherPositionUpdate)
{
    // the 2-D tests' formulas with gravity along -z: v = -g dt z-hat; r = r^n - g dt^2 z-hat
    // (corrected) or r^n - g dt^2/2 z-hat (trapezoidal); x and y unchanged
    for (const auto& [update, fraction] : {std::pair<std::string, scalar>{"corrected", 1.0},
                                           std::pair<std::string, scalar>{"trapezoidal", 0.5}})
    {
        ParticleSet one;
        one.add(Vector(0.3, 0.2, 1), ParticleType::fluid, 0);
        solver::Solver s(makeCase("freeFall3D-" + update, "positionUpdate " + update + ";",
                                  solution, 3),
                         std::move(one));
        s.step(dt, 1);
        const ParticleSet& p = s.particles();
        EXPECT_EQ(p.velocity[0], Vector(0, 0, -g * dt)) << update;
        EXPECT_DOUBLE_EQ(p.position[0].z(), 1 - fraction * g * dt * dt) << update;
        EXPECT_EQ(p.position[0].x(), 0.3) << update;
        EXPECT_EQ(p.position[0].y(), 0.2) << update;
        EXPECT_EQ(p.freeSurface[0], 1);
    }
}

TEST(Solver3D, oneStepOfAColumnAtRestPushesAgainstGravityAndKeepsItsSymmetry)
{
    // the 2-D test in 3-D: water 0.12 m deep (6 x 6 x 6 particles) at rest in a tank with
    // walls and dummies, z vertical, negative pressure kept
    const io::Dictionary regions = io::Dictionary::parse(R"(regions {
        water { type fluidBox; min (0 0 0); max (0.12 0.12 0.12); hydrostaticPressure yes; }
        tank  { type tank; min (0 0 0); max (0.12 0.12 0.2); openTop yes; }
    })", "createParticlesDict", "createParticlesDict");
    std::ostringstream log;
    ParticleSet particles =
        generation::generateParticles(regions, L0, 3, rho, Vector(0, 0, -g), log);
    const ParticleSet initial = particles;
    solver::Solver s(makeCase("columnAtRest3D", "",
                              "pressure { solver CHOLMOD; clampNegative no; }\n"
                              "freeSurface { model numberDensity; }\n"
                              "wallRepulsion { model none; }\n",
                              3),
                     std::move(particles));
    s.step(dt, 1);
    const ParticleSet& p = s.particles();
    const int n = 6;
    ASSERT_EQ(p.count(ParticleType::fluid), n * n * n);
    EXPECT_LT(s.lastSolve()->finalResidual, 1e-12);
    // the particle of each lattice site (i, j, k), from the initial positions
    std::map<std::array<long, 3>, std::size_t> site;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!p.isFluid(i))
        {
            EXPECT_EQ(p.position[i], initial.position[i]);
            continue;
        }
        const Vector& r = initial.position[i];
        site[{std::lround(r.x() / L0 - 0.5), std::lround(r.y() / L0 - 0.5),
              std::lround(r.z() / L0 - 0.5)}] = i;
        if (p.freeSurface[i]) { EXPECT_EQ(p.pressure[i], 0); }
    }
    ASSERT_EQ(site.size(), static_cast<std::size_t>(n * n * n));
    // the pressure rises with depth and the fluid below the top rows falls slower than freely
    for (long i = 0; i < n; ++i)
        for (long j = 0; j < n; ++j)
            for (long k = 0; k + 3 < n; ++k)
            {
                const std::size_t below = site.at({i, j, k}), above = site.at({i, j, k + 1});
                EXPECT_GT(p.pressure[below], p.pressure[above]) << i << " " << j << " " << k;
                EXPECT_GT(p.velocity[below].z(), -g * dt) << i << " " << j << " " << k;
            }
    // the tank's symmetries: the mirrors x -> 0.12 - x and y -> 0.12 - y, and x <-> y
    for (long i = 0; i < n; ++i)
        for (long j = 0; j < n; ++j)
            for (long k = 0; k < n; ++k)
            {
                const std::size_t a = site.at({i, j, k}), mx = site.at({n - 1 - i, j, k}),
                                  my = site.at({i, n - 1 - j, k}), swap = site.at({j, i, k});
                const scalar tolerance = 1e-9 * std::abs(p.pressure[a]) + 1e-9;
                EXPECT_NEAR(p.pressure[a], p.pressure[mx], tolerance);
                EXPECT_NEAR(p.pressure[a], p.pressure[my], tolerance);
                EXPECT_NEAR(p.pressure[a], p.pressure[swap], tolerance);
                const Vector& v = p.velocity[a];
                EXPECT_NEAR((v - Vector(-p.velocity[mx].x(), p.velocity[mx].y(),
                                        p.velocity[mx].z())).norm(), 0, 1e-12);
                EXPECT_NEAR((v - Vector(p.velocity[my].x(), -p.velocity[my].y(),
                                        p.velocity[my].z())).norm(), 0, 1e-12);
                EXPECT_NEAR((v - Vector(p.velocity[swap].y(), p.velocity[swap].x(),
                                        p.velocity[swap].z())).norm(), 0, 1e-12);
            }
}

TEST(Solver, theStableStepIsTheCourantOrTheViscousLimit)
{
    // eq. (12): maxCo L0 / v_max; eq. (13)-(14): 0.125 L0^2 / nu
    EXPECT_DOUBLE_EQ(solver::stableTimeStep(2.0, L0, 1e-6, 0.1), 0.1 * L0 / 2.0);
    EXPECT_DOUBLE_EQ(solver::stableTimeStep(0, L0, 1e-2, 0.1), 0.125 * L0 * L0 / 1e-2);
    EXPECT_DOUBLE_EQ(solver::stableTimeStep(1e-3, L0, 1e-2, 0.1), 0.125 * L0 * L0 / 1e-2);

    ParticleSet moving = singleParticle();
    moving.velocity[0] = Vector(3, 4, 0);
    solver::Solver s(makeCase("stableStep", "", solution), std::move(moving));
    EXPECT_DOUBLE_EQ(s.maxFluidSpeed(), 5);
    EXPECT_DOUBLE_EQ(s.stableDeltaT(0.2), 0.2 * L0 / 5);
}
