// The weakly compressible scheme (Jandaghian & Shakibaeinia 2020): the Tait equation of state,
// the density diffusion (zero for a uniform and for the hydrostatic density, conservative
// otherwise), a water column at rest that stays at rest at rho g h, the substep count, and the
// messages of bad input.

#include "generation/ParticleGenerator.hpp"
#include "kernel/KoshizukaOkaWeight.hpp"
#include "neighbours/CellList.hpp"
#include "operators/DensityDiffusionMolteniColagrossi2009.hpp"
#include "operators/LaplacianModel.hpp"
#include "pressure/WeaklyCompressibleJandaghianShakibaeinia2020.hpp"
#include "solver/Solver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace mps;
namespace fs = std::filesystem;
using WC = pressure::WeaklyCompressibleJandaghianShakibaeinia2020;

namespace {

constexpr scalar rho0 = 1000, g = 9.81;

void writeFile(const fs::path& path, const std::string& text)
{
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

/// A 2-D case for L0 with system/mpsSolution = solution.
io::Case makeCase(const std::string& name, scalar L0, const std::string& solution)
{
    const fs::path dir = fs::path(MPS_TEST_TMP) / "weaklyCompressible" / name;
    fs::remove_all(dir);
    writeFile(dir / "constant/transportProperties", "rho 1000; nu 1e-6;\n");
    writeFile(dir / "constant/g", "value (0 -9.81 0);\n");
    writeFile(dir / "constant/particleProperties", "L0 " + std::to_string(L0) + "; dimension 2;\n");
    writeFile(dir / "system/mpsSchemes", "");
    writeFile(dir / "system/mpsSolution", solution);
    return io::Case(dir);
}

/// Water width x depth at rest in a tank (one wall layer, two dummy layers, open top), at the
/// hydrostatic pressure.
ParticleSet column(scalar L0, scalar width, scalar depth)
{
    generation::ParticleGenerator generator(L0, 2);
    generator.addFluidBox("water", Vector::Zero(), Vector(width, depth, 0), Vector::Zero(), true,
                          rho0, g);
    generator.addTank("tank", Vector::Zero(), Vector(width, depth + 4 * L0, 0), true, 1, 2);
    return generator.build();
}

const std::string wcSolution = R"(
pressureScheme
{
    model weaklyCompressible;
    weaklyCompressibleCoeffs { soundSpeed 20; }
}
pressure { solver CHOLMOD; }
freeSurface { model numberDensity; }
wallPressure { model Adami2012; }
)";

} // namespace

TEST(WeaklyCompressible, taitEquationOfState)
{
    const scalar c0 = 30, gamma = 7;
    EXPECT_EQ(WC::taitPressure(rho0, rho0, c0, gamma), 0);
    // p = c0^2 rho0/gamma ((rho/rho0)^gamma - 1), by hand at 1 % compression
    EXPECT_NEAR(WC::taitPressure(1010, rho0, c0, gamma), 900.0 * 1000 / 7 * (1.0721353521 - 1),
                1e-4);
    // linearised at rho0: dp/drho = c0^2
    EXPECT_NEAR(WC::taitPressure(rho0 + 1e-3, rho0, c0, gamma) / 1e-3, c0 * c0, 1e-2);
    // an expansion gives a negative pressure
    EXPECT_LT(WC::taitPressure(990, rho0, c0, gamma), 0);
    // the inverse
    for (const scalar p : {0.0, 50.0, 5886.0, 1e5})
        EXPECT_NEAR(WC::taitPressure(WC::taitDensity(p, rho0, c0, gamma), rho0, c0, gamma), p,
                    1e-9 * (1 + p));
}

namespace {

/// A column in a tank with its neighbours and the eq. (10) Laplacian.
struct DiffusionCase
{
    static constexpr scalar L0 = 0.02, c0 = 20;
    ParticleSet particles = column(L0, 0.2, 0.2);
    kernel::Kernel kernel{
        std::make_unique<kernel::KoshizukaOkaWeight>(), 2.1 * L0, 2.1 * L0, 2.1 * L0, L0, 2};
    NeighbourList list;
    kernel::PairWeights weights;
    std::unique_ptr<operators::LaplacianModel> laplacian;

    DiffusionCase()
    {
        CellList(2).build(particles, kernel.maxRadius(), list);
        kernel.weigh(list, weights);
        laplacian = operators::laplacianModels().New("KoshizukaOka1996", io::Dictionary(), kernel);
    }
    scalarField diffusion(const scalarField& rho, const Vector& slope)
    {
        scalarField D;
        operators::densityDiffusion(particles, list, laplacian->pairWeights(list, weights),
                                    laplacian->coefficient(), rho, slope, D);
        return D;
    }
};

} // namespace

TEST(WeaklyCompressible, densityDiffusionVanishesForAUniformAndForTheHydrostaticDensity)
{
    DiffusionCase c;
    const std::size_t n = c.particles.size();
    // uniform density, no hydrostatic part: zero at every particle, surface and walls included
    const scalarField D0 = c.diffusion(scalarField(n, 1003.0), Vector::Zero());
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(D0[i], 0) << i;
    // the hydrostatic density rho0 + rho0 g.(r - r_s)/c0^2: zero to round-off, whereas the
    // plain Molteni-Colagrossi term (no hydrostatic part) is not zero at the surface and walls
    const Vector slope = rho0 / (c.c0 * c.c0) * Vector(0, -g, 0);
    scalarField rho(n, rho0);
    for (std::size_t i = 0; i < n; ++i)
        rho[i] = rho0 + slope.dot(c.particles.position[i] - Vector(0, 0.2, 0));
    const scalarField D = c.diffusion(rho, slope);
    const scalarField plain = c.diffusion(rho, Vector::Zero());
    scalar largestPlain = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!c.particles.hasPressure(i)) continue;
        EXPECT_NEAR(D[i], 0, 1e-6) << i;
        largestPlain = std::max(largestPlain, std::abs(plain[i]));
    }
    EXPECT_GT(largestPlain, 1e3); // kg/m^3 per m^2: the term the hydrostatic part removes
}

TEST(WeaklyCompressible, densityDiffusionSmoothsAPeakAndConservesMass)
{
    DiffusionCase c;
    const std::size_t n = c.particles.size();
    scalarField rho(n, rho0);
    std::size_t peak = n;
    for (std::size_t i = 0; i < n; ++i)
        if (c.particles.isFluid(i) &&
            (c.particles.position[i] - Vector(0.11, 0.11, 0)).norm() < 1e-9)
            peak = i;
    ASSERT_LT(peak, n);
    rho[peak] = rho0 + 5;
    const scalarField D = c.diffusion(rho, Vector::Zero());
    EXPECT_LT(D[peak], 0);
    scalar total = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (i != peak && c.particles.hasPressure(i))
        {
            EXPECT_GE(D[i], 0) << i;
        }
        total += D[i];
    }
    // symmetric pair weights: what the peak loses its neighbours gain
    EXPECT_NEAR(total, 0, 1e-9 * std::abs(D[peak]));
}

TEST(WeaklyCompressible, substepsAreTheCourantLimitOfTheSoundSpeed)
{
    ParticleSet p = column(0.02, 0.1, 0.1);
    solver::Solver s(makeCase("substeps", 0.02, wcSolution), std::move(p));
    // courant 0.2: h = 0.2 x 0.02 / 20 = 2e-4 s
    const auto* wc = dynamic_cast<const WC*>(&s.pressureScheme());
    ASSERT_NE(wc, nullptr);
    EXPECT_EQ(wc->substeps(0.001), 5);
    EXPECT_EQ(wc->substeps(0.0011), 6);
    EXPECT_EQ(wc->substeps(1e-5), 1);
    // the initial density is the Tait density of the hydrostatic pressure
    for (std::size_t i = 0; i < s.particles().size(); ++i)
    {
        if (!s.particles().hasPressure(i)) continue;
        EXPECT_NEAR(WC::taitPressure(wc->density()[i], rho0, 20, 7), s.particles().pressure[i],
                    1e-9 * (1 + s.particles().pressure[i]));
    }
}

TEST(WeaklyCompressible, aColumnAtRestStaysAtRestAtRhoGH)
{
    // 10 x 10 particles, 0.2 m deep, c0 = 20 m/s, artificial viscosity 0.02 (without it the
    // square lattice rearranges, as a weakly compressible particle lattice does, and takes
    // longer to settle): 1 s = 5000 substeps, 100 acoustic crossings of the column
    constexpr scalar L0 = 0.02, width = 0.2, depth = 0.2, dt = 0.001;
    // serial: 5000 substeps of 300 particles are bound by the threads' barriers (on the shared
    // 2-core machine 90 s with two threads, 0.4 s with one); the result does not depend on it
    omp_set_num_threads(1);
    solver::Solver s(makeCase("columnAtRest", L0,
                              R"(
pressureScheme
{
    model weaklyCompressible;
    weaklyCompressibleCoeffs { soundSpeed 20; artificialViscosity 0.02; }
}
pressure { solver CHOLMOD; }
freeSurface { model numberDensity; }
wallPressure { model Adami2012; }
)"),
                     column(L0, width, depth));
    for (label k = 1; k <= 1000; ++k)
        s.step(dt, k);
    const ParticleSet& p = s.particles();
    ASSERT_EQ(p.count(ParticleType::fluid), 100);
    // at rest: the fastest particle slower than 1 % of sqrt(g depth) (measured: 0.4 %; the
    // walls at p = 0, or no density diffusion's hydrostatic correction, give several %)
    EXPECT_LT(s.maxFluidSpeed(), 0.01 * std::sqrt(g * depth));
    // every particle within 5 % of rho g depth of rho g h, h below the initial surface
    // (measured: 3.1 %), and the sum over the particles more than 2 L0 deep within 5 % of the
    // sum of rho g h (measured: 3.6 % low, the column has settled by about 0.5 L0)
    scalar sumP = 0, sumHydrostatic = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!p.isFluid(i)) continue;
        const scalar h = depth - p.position[i].y();
        EXPECT_NEAR(p.pressure[i], rho0 * g * h, 0.05 * rho0 * g * depth)
            << "y = " << p.position[i].y();
        if (h < 2 * L0) continue;
        sumP += p.pressure[i];
        sumHydrostatic += rho0 * g * h;
    }
    EXPECT_NEAR(sumP / sumHydrostatic, 1, 0.05);
}

TEST(WeaklyCompressible, anUnknownSchemeIsAnErrorListingTheSchemes)
{
    try
    {
        solver::Solver s(makeCase("unknownWord", 0.02,
                                  "pressureScheme\n{\n    model weaklyCompresible;\n}\n"
                                  "pressure { solver CHOLMOD; }\n"
                                  "freeSurface { model numberDensity; }\n"),
                         column(0.02, 0.1, 0.1));
        FAIL() << "no error for an unknown scheme";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.message(), "Unknown model 'weaklyCompresible' in dictionary "
                               "\"system/mpsSolution/pressureScheme\"\n\nValid model words are "
                               ":\n2\n(\n    semiImplicit\n    weaklyCompressible\n)\n");
        EXPECT_TRUE(e.file().ends_with("/unknownWord/system/mpsSolution")) << e.file();
        EXPECT_EQ(e.line(), 3);
    }
}

TEST(WeaklyCompressible, aMissingSoundSpeedIsAnErrorAndAnUnknownKeywordAWarning)
{
    try
    {
        solver::Solver s(makeCase("noSoundSpeed", 0.02,
                                  "pressureScheme { model weaklyCompressible; }\n"
                                  "pressure { solver CHOLMOD; }\n"
                                  "freeSurface { model numberDensity; }\n"),
                         column(0.02, 0.1, 0.1));
        FAIL() << "no error without soundSpeed";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.message(), "weaklyCompressibleCoeffs needs soundSpeed, the speed of sound c0 "
                               "in m/s (about 10 times the fastest flow speed)");
    }
    testing::internal::CaptureStderr();
    solver::Solver s(makeCase("unknownKeyword", 0.02,
                              "pressureScheme\n{\n    model weaklyCompressible;\n"
                              "    weaklyCompressibleCoeffs { soundSpeed 20; sounSpeed 30; }\n}\n"
                              "pressure { solver CHOLMOD; }\n"
                              "freeSurface { model numberDensity; }\n"),
                     column(0.02, 0.1, 0.1));
    const std::string warning = testing::internal::GetCapturedStderr();
    EXPECT_NE(warning.find("unknown keyword sounSpeed in dictionary "
                           "\"system/mpsSolution/pressureScheme/weaklyCompressibleCoeffs\" is "
                           "ignored; valid keywords: soundSpeed gamma densityDiffusion courant "
                           "clampNegative"),
              std::string::npos)
        << warning;
}
