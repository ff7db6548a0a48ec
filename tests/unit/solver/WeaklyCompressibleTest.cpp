// The weakly compressible scheme (Jandaghian & Shakibaeinia 2020): the Tait equation of state,
// the density diffusion (zero for a uniform and for the hydrostatic density, conservative
// otherwise), a water column at rest that stays at rest at rho g h, the substep count, the
// messages of bad input and the semi-implicit entries it does not read; in 3-D the density
// diffusion, the initial state's equation of state and the pressure gradient of one substep of
// a column at rest against hand sums.

#include "generation/ParticleGenerator.hpp"
#include "kernel/KoshizukaOkaWeight.hpp"
#include "neighbours/CellList.hpp"
#include "operators/DensityDiffusionMolteniColagrossi2009.hpp"
#include "operators/LaplacianModel.hpp"
#include "shifting/ParticleShifting.hpp"
#include "solver/WeaklyCompressibleJandaghianShakibaeinia2020.hpp"
#include "solver/Solver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace mps;
namespace fs = std::filesystem;
using WC = solver::WeaklyCompressibleJandaghianShakibaeinia2020;

namespace {

constexpr scalar rho0 = 1000, g = 9.81;

void writeFile(const fs::path& path, const std::string& text)
{
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

/// A case for L0 with system/mpsSolution = solution; 2-D (gravity along -y) or 3-D (along -z).
io::Case makeCase(const std::string& name, scalar L0, const std::string& solution,
                  int dimension = 2)
{
    const fs::path dir = fs::path(MPS_TEST_TMP) / "weaklyCompressible" / name;
    fs::remove_all(dir);
    writeFile(dir / "constant/transportProperties", "rho 1000; nu 1e-6;\n");
    writeFile(dir / "constant/g",
              dimension == 2 ? "value (0 -9.81 0);\n" : "value (0 0 -9.81);\n");
    writeFile(dir / "constant/particleProperties", "L0 " + std::to_string(L0) + "; dimension " +
                                                       std::to_string(dimension) + ";\n");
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

/// The same in 3-D: water width x width x depth in a tank (one wall layer, two dummy layers,
/// open top), z vertical.
ParticleSet column3(scalar L0, scalar width, scalar depth)
{
    generation::ParticleGenerator generator(L0, 3);
    generator.addFluidBox("water", Vector::Zero(), Vector(width, width, depth), Vector::Zero(),
                          true, rho0, g);
    generator.addTank("tank", Vector::Zero(), Vector(width, width, depth + 4 * L0), true, 1, 2);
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
        EXPECT_NEAR(WC::taitPressure(s.particles().density[i], rho0, 20, 7), s.particles().pressure[i],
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

// The scheme in 3-D: the density diffusion, the equation of state of the initial state and
// the momentum equation's pressure gradient on a column in a 3-D tank (z vertical).

TEST(WeaklyCompressible3D, densityDiffusionVanishesForTheHydrostaticDensityAndConservesMass)
{
    constexpr scalar L0 = 0.02, c0 = 20, depth = 0.12;
    ParticleSet p = column3(L0, 0.12, depth);
    const kernel::Kernel kernel(std::make_unique<kernel::KoshizukaOkaWeight>(), 2.1 * L0, 2.1 * L0,
                                2.1 * L0, L0, 3);
    NeighbourList list;
    CellList(3).build(p, kernel.maxRadius(), list);
    kernel::PairWeights weights;
    kernel.weigh(list, weights);
    const auto laplacian =
        operators::laplacianModels().New("KoshizukaOka1996", io::Dictionary(), kernel);
    auto diffusion = [&](const scalarField& rho, const Vector& slope) {
        scalarField D;
        operators::densityDiffusion(p, list, laplacian->pairWeights(list, weights),
                                    laplacian->coefficient(), rho, slope, D);
        return D;
    };
    const std::size_t n = p.size();
    // uniform: zero at every particle, the faces, edges and corners of the water included
    const scalarField D0 = diffusion(scalarField(n, 1003.0), Vector::Zero());
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(D0[i], 0) << i;
    // the hydrostatic density rho0 + rho0 g.(r - r_s)/c0^2 along z: zero to round-off, the
    // plain term not (the one-sided sums at the surface and the walls)
    const Vector slope = rho0 / (c0 * c0) * Vector(0, 0, -g);
    scalarField rho(n, rho0);
    for (std::size_t i = 0; i < n; ++i)
        rho[i] = rho0 + slope.dot(p.position[i] - Vector(0, 0, depth));
    const scalarField D = diffusion(rho, slope), plain = diffusion(rho, Vector::Zero());
    scalar largestPlain = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!p.hasPressure(i)) continue;
        EXPECT_NEAR(D[i], 0, 1e-6) << p.position[i].transpose();
        largestPlain = std::max(largestPlain, std::abs(plain[i]));
    }
    EXPECT_GT(largestPlain, 1e3);
    // a peak of 5 kg/m^3 in the middle: it loses what its neighbours gain
    std::size_t peak = n;
    for (std::size_t i = 0; i < n; ++i)
        if (p.isFluid(i) && (p.position[i] - Vector(0.05, 0.05, 0.05)).norm() < 1e-9) peak = i;
    ASSERT_LT(peak, n);
    scalarField bump(n, rho0);
    bump[peak] += 5;
    const scalarField Dp = diffusion(bump, Vector::Zero());
    EXPECT_LT(Dp[peak], 0);
    scalar total = 0;
    int gaining = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (i != peak && p.hasPressure(i))
        {
            EXPECT_GE(Dp[i], 0) << i;
            gaining += Dp[i] > 0;
        }
        total += Dp[i];
    }
    EXPECT_EQ(gaining, 32) << "the 32 neighbours of a 3-D lattice site within 2.1 L0";
    EXPECT_NEAR(total, 0, 1e-9 * std::abs(Dp[peak]));
}

TEST(WeaklyCompressible3D, oneSubstepOfAColumnAtRestBalancesGravityBelowTheSurface)
{
    // 6 x 6 x 6 particles, 0.12 m deep (L0 = 0.02 m), c0 = 20 m/s: h = 0.2 L0/c0 = 2e-4 s, so
    // a step of 1e-4 s is one substep, whose velocity comes from the initial state alone:
    //   Du/Dt = -1/rho_i d/n0 sum_j (p_i + p_j) r_ij/|r_ij|^2 w_ij + g
    // With p = rho0 g (H - z) on the fluid, the walls and (Adami2012) the dummies, p is linear
    // over every neighbourhood reaching no higher than the top layer: there the 2 p_i part
    // sums to 0 and sum_j z_ij^2/r^2 w = n0/3, so the sum is -n0/d rho0 g z-hat (d = 3) and
    //   a_z = g (rho0/rho_i F - 1),   F = 1,
    // rho_i the Tait density of p_i: the initial state is at rest to O(p/(rho0 c0^2)) only
    // (rho0/rho_i - 1 = -0.27 % at the floor; with d = 2 in place of 3, F = 2/3: a fall at
    // g/3). The top layer (z = H - L0/2, p_i = rho0 g L0/2) has its neighbours below only (9 at
    // one spacing down, 1 at two):
    //   F = 3/n0 L0 sum_below |z_ij|/r^2 w + 1/2,
    //   L0 sum_below = 1.1 + 4 (1/2)(2.1/sqrt2 - 1) + 4 (1/3)(2.1/sqrt3 - 1) + (2/4)(0.05)
    //                = 2.3781,   F = 0.99479
    // (away from the side walls, whose dry dummies above H carry p = 0).
    constexpr scalar L0 = 0.02, H = 0.12, dt = 1e-4, c0 = 20;
    omp_set_num_threads(1);
    solver::Solver s(makeCase("columnAtRest3D", L0, wcSolution, 3), column3(L0, H, H));
    const auto* wc = dynamic_cast<const WC*>(&s.pressureScheme());
    ASSERT_NE(wc, nullptr);
    EXPECT_EQ(wc->substeps(dt), 1);
    EXPECT_EQ(wc->substeps(0.001), 5);
    const ParticleSet& p = s.particles();
    ASSERT_EQ(p.count(ParticleType::fluid), 216);
    // the initial state: the Tait density of rho0 g (H - z), fluid and walls (the walls'
    // pressure extrapolated from the fluid, eq. 27 of Adami et al.: exact for it)
    auto hydrostatic = [&](const Vector& r) { return std::max(rho0 * g * (H - r.z()), 0.0); };
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!p.hasPressure(i)) continue;
        EXPECT_NEAR(p.pressure[i], hydrostatic(p.position[i]), 1e-9 * rho0 * g * H)
            << p.position[i].transpose();
        EXPECT_NEAR(p.density[i], WC::taitDensity(hydrostatic(p.position[i]), rho0, c0, 7),
                    1e-9)
            << p.position[i].transpose();
    }
    s.step(dt, 1);
    const scalar n0 = 14.418575408286728; // the 3-D lattice sum, KernelTest
    const scalar below = 1.1 + 2 * (2.1 / std::sqrt(2.0) - 1) +
                         4.0 / 3 * (2.1 / std::sqrt(3.0) - 1) + 0.5 * 0.05;
    const scalar topF = 3 / n0 * below + 0.5;
    EXPECT_NEAR(topF, 0.99479, 1e-5);
    // rho0/rho_i at the particle's initial height (it has moved by h^2 a, 1e-11 m)
    auto densityRatio = [&](const Vector& r) {
        return rho0 / WC::taitDensity(hydrostatic(r), rho0, c0, 7);
    };
    int deep = 0, top = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!p.isFluid(i)) continue;
        const Vector& r = p.position[i];
        const Vector v = p.velocity[i];
        scalar F = 0;
        if (r.z() < H - 2 * L0)
            F = 1, ++deep; // every neighbour at or below the top layer
        else if (r.z() > H - L0 && std::abs(r.x() - H / 2) < L0 && std::abs(r.y() - H / 2) < L0)
            F = topF, ++top;
        else
            continue;
        EXPECT_NEAR(v.z(), dt * g * (densityRatio(r) * F - 1), 1e-9 * g * dt) << r.transpose();
        EXPECT_NEAR(v.x(), 0, 1e-12 * g * dt) << r.transpose();
        EXPECT_NEAR(v.y(), 0, 1e-12 * g * dt) << r.transpose();
    }
    EXPECT_EQ(deep, 4 * 36);
    EXPECT_EQ(top, 4);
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

// What only the semi-implicit scheme reads is not required here, and what is present of it is
// named once in the log; the semi-implicit scheme still requires pressure { }.
TEST(WeaklyCompressible, readsNoPressureEquationAndNamesTheUnusedEntries)
{
    testing::internal::CaptureStdout();
    {
        solver::Solver s(makeCase("noPressure", 0.02,
                                  "pressureScheme { model weaklyCompressible; "
                                  "weaklyCompressibleCoeffs { soundSpeed 20; } }\n"
                                  "freeSurface { model numberDensity; }\n"),
                         column(0.02, 0.1, 0.1));
    }
    const std::string withoutPressure = testing::internal::GetCapturedStdout();
    EXPECT_EQ(withoutPressure.find("not used by pressureScheme"), std::string::npos)
        << withoutPressure;
    EXPECT_EQ(withoutPressure.find("Selecting pressure solver"), std::string::npos);

    testing::internal::CaptureStdout();
    {
        solver::Solver s(makeCase("unused", 0.02,
                                  wcSolution + "collision { model none; }\n"),
                         column(0.02, 0.1, 0.1));
        s.step(1e-3, 1);
    }
    const std::string log = testing::internal::GetCapturedStdout();
    const std::string line = "    not used by pressureScheme weaklyCompressible: pressure, "
                             "collision (system/mpsSolution)\n";
    const auto at = log.find(line);
    EXPECT_NE(at, std::string::npos) << log;
    EXPECT_EQ(log.find(line, at + 1), std::string::npos) << "named more than once:\n" << log;

    try
    {
        solver::Solver s(makeCase("semiImplicitNeedsPressure", 0.02,
                                  "freeSurface { model numberDensity; }\n"),
                         column(0.02, 0.1, 0.1));
        FAIL() << "no error for the semi-implicit scheme without pressure { }";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.message(), "keyword pressure is undefined in dictionary "
                               "\"system/mpsSolution\"");
    }
}

namespace {

/// A shifting that spreads every fluid particle from (0.1, 0.1) by 1e-4 of its distance: a
/// uniform expansion, whose divergence is 2e-4 in 2-D.
class UniformExpansion : public shifting::ParticleShifting
{
public:
    static constexpr scalar rate = 1e-4;
    UniformExpansion(const io::Dictionary&, scalar) {}
    word name() const override { return "testUniformExpansion"; }
    void shift(ParticleSet& particles, const NeighbourList&, const std::vector<scalar>&,
               const kernel::Kernel&) override
    {
        for (std::size_t i = 0; i < particles.size(); ++i)
            if (particles.isFluid(i))
                particles.position[i] += rate * (particles.position[i] - Vector(0.1, 0.1, 0));
    }
};
const bool expansionAdded =
    shifting::shiftingModels().add<UniformExpansion>("testUniformExpansion");

} // namespace

// shiftingInContinuity yes: rho_i <- rho_i (1 - <div dr>_i). One substep of a column whose
// shifting spreads it uniformly: a fluid particle whose support is full of fluid (its
// divergence exact on the lattice) ends with the density of the run without the term times
// 1 - d rate (to the rate squared); without the term the shift leaves the density alone.
TEST(WeaklyCompressible, shiftingInContinuityTakesTheShiftsDivergenceIntoTheDensity)
{
    auto oneSubstep = [](const std::string& name, const std::string& shiftingInContinuity) {
        solver::Solver s(makeCase(name, 0.02,
                                  "pressureScheme { model weaklyCompressible; "
                                  "weaklyCompressibleCoeffs { soundSpeed 20; "
                                  "shiftingInContinuity " +
                                      shiftingInContinuity +
                                      "; } }\nfreeSurface { model numberDensity; }\n"
                                      "wallPressure { model Adami2012; }\n"
                                      "shifting { model testUniformExpansion; }\n"),
                         column(0.02, 0.2, 0.2));
        s.step(1e-4, 1); // one substep (h = 2e-4 s)
        return s.particles();
    };
    const ParticleSet with = oneSubstep("shiftingInContinuity", "yes");
    const ParticleSet without = oneSubstep("shiftingNotInContinuity", "no");
    int interior = 0;
    for (std::size_t i = 0; i < with.size(); ++i)
    {
        if (!with.isFluid(i)) continue;
        // the same particle, moved by the same flow and shift in both runs
        ASSERT_EQ(with.id[i], without.id[i]);
        ASSERT_EQ(with.position[i], without.position[i]);
        const Vector& r = with.position[i];
        if (std::abs(r.x() - 0.1) > 0.045 || std::abs(r.y() - 0.1) > 0.045) continue;
        ++interior;
        // r_ij is taken after the shift, (1 + rate) times its length before
        const scalar rate = UniformExpansion::rate;
        EXPECT_NEAR(with.density[i] / without.density[i], 1 - 2 * rate * (1 + rate), 1e-11)
            << r.transpose();
    }
    EXPECT_EQ(interior, 16);
}
