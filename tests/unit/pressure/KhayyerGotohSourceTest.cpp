// The PPE sources of Khayyer & Gotoh: the higher-order source (2009) against hand sums on a
// lattice (converging flow, rest), its sign through the PPE; the error-compensating source
// (2011) equal to it where the errors it compensates vanish, and against hand sums where
// they do not; what each says about bad input. Both again on a 3-D lattice with the 3-D
// kernel: the HS of a linear velocity field (-tr A S/3 inside, zero for a divergence-free
// field), its sign through the PPE, the ECS terms vanishing at rest and at n0, and the hand
// sums of both terms.

#include "../TestLattice.hpp"
#include "freeSurface/NumberDensitySurface.hpp"
#include "kernel/KoshizukaOkaWeight.hpp"
#include "neighbours/CellList.hpp"
#include "operators/NumberDensityRate.hpp"
#include "operators/Operators.hpp"
#include "pressure/CholmodSolver.hpp"
#include "pressure/ErrorCompensatingSourceKhayyerGotoh2011.hpp"
#include "pressure/HigherOrderSourceKhayyerGotoh2009.hpp"
#include "pressure/PressureEquation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace mps;

namespace {

constexpr scalar L0 = 0.01, dt = 1e-3, rho = 1000;
const Vector centre(0.055, 0.055, 0);

/// A 12 x 12 lattice of spacing a L0 with its neighbours, weights and number density, and a
/// row for every particle.
struct Block
{
    ParticleSet particles;
    kernel::Kernel kernel{std::make_unique<kernel::KoshizukaOkaWeight>(), 2.1 * L0, 2.1 * L0,
                          2.1 * L0, L0, 2};
    NeighbourList list;
    kernel::PairWeights weights;
    std::vector<int> rows;

    explicit Block(scalar a) : particles(test::lattice(12, 12, a * L0)), rows(particles.size())
    {
        CellList(2).build(particles, kernel.maxRadius(), list);
        kernel.weigh(list, weights);
        operators::numberDensity(particles, list, weights.numberDensity, particles.numberDensity);
        std::iota(rows.begin(), rows.end(), 0);
    }
    /// v = -c (r - centre): uniform contraction at rate c (expansion for c < 0).
    void converge(scalar c)
    {
        for (std::size_t i = 0; i < particles.size(); ++i)
            particles.velocity[i] = -c * (particles.position[i] - centre);
    }
    pressure::VectorX source(pressure::PressureSource& s)
    {
        pressure::VectorX b;
        s.compute(particles, list, weights, rows, dt, b);
        return b;
    }
    bool interior(std::size_t i) const { return test::interior(static_cast<int>(i), 12, 12, 2); }
};

/// sum_j re/r_j over the 12 neighbours inside 2.1 L0 of a lattice of spacing a L0 (at a L0,
/// sqrt2 a L0, 2 a L0): Dn/Dt = c times this under uniform contraction at rate c.
scalar contractionSum(scalar a) { return 2.1 / a * (6 + 2 * std::sqrt(2.0)); }

} // namespace

TEST(HigherOrderSource, convergingFlowGivesTheLatticeSum)
{
    // b = rho/(n0 dt) Dn/Dt = rho/(n0 dt) c sum_j re/r_j inside (all 12 neighbours present)
    Block s(1.0);
    const scalar c = 0.5;
    s.converge(c);
    pressure::HigherOrderSourceKhayyerGotoh2009 hs(rho, s.kernel);
    const pressure::VectorX b = s.source(hs);
    const scalar expected = rho / (s.kernel.n0() * dt) * c * contractionSum(1.0);
    int interior = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i)
    {
        if (!s.interior(i)) continue;
        ++interior;
        EXPECT_NEAR(b[static_cast<Eigen::Index>(i)], expected, 1e-9 * expected) << i;
    }
    EXPECT_EQ(interior, 64);
    // against -rho/dt div v = 2 rho c/dt (the mixed source's divergence term, exact on the
    // lattice): 1.4175 times larger with this weight
    EXPECT_NEAR(expected / (2 * rho * c / dt), 1.4175, 1e-4);
}

TEST(HigherOrderSource, isZeroAtRestWhateverTheNumberDensity)
{
    Block s(0.98); // squeezed: n > n0 inside, which eq. 4 would push apart
    pressure::HigherOrderSourceKhayyerGotoh2009 hs(rho, s.kernel);
    const pressure::VectorX b = s.source(hs);
    for (Eigen::Index r = 0; r < b.size(); ++r) EXPECT_EQ(b[r], 0.0) << r;
    EXPECT_GT(s.particles.numberDensity[6 * 12 + 6], 1.02 * s.kernel.n0());
}

namespace {

/// Uniform contraction of a lattice (Block or Block3) at rest spacing, its surface detected by
/// the number density, solved through the PPE with the higher-order source: the pressure is
/// positive at every interior particle, the flow resisted.
template <class Lattice>
void expectConvergingFlowRaisesThePressure()
{
    Lattice s(1.0);
    s.converge(0.5);
    freeSurface::NumberDensitySurface(0.97, s.kernel.n0())
        .detect(s.particles, s.list, s.particles.numberDensity, s.particles.freeSurface);
    pressure::CholmodSolver cholmod;
    pressure::HigherOrderSourceKhayyerGotoh2009 hs(rho, s.kernel);
    pressure::PressureEquation ppe(s.kernel, false, cholmod, hs);
    ppe.solve(s.particles, s.list, s.weights, dt);
    ASSERT_GT(ppe.matrix().rows(), 0);
    for (std::size_t i = 0; i < s.particles.size(); ++i)
        if (s.interior(i))
        {
            EXPECT_GT(s.particles.pressure[i], 0) << i;
        }
}

} // namespace

TEST(HigherOrderSource, resistsConvergingFlowThroughThePressureEquation)
{
    expectConvergingFlowRaisesThePressure<Block>();
}

TEST(ErrorCompensatingSource, isTheHigherOrderSourceWhenTheStepStartsAtRest)
{
    // v^n = 0: (Dn/Dt)^n = 0, so alpha2 = 0 and the alpha1 term is 0 whatever n^n - n0
    Block s(0.98);
    pressure::HigherOrderSourceKhayyerGotoh2009 hs(rho, s.kernel);
    pressure::ErrorCompensatingSourceKhayyerGotoh2011 ecs(rho, s.kernel);
    ecs.startOfStep(s.particles, s.list, s.weights);
    s.converge(0.5);
    const pressure::VectorX bHS = s.source(hs), bECS = s.source(ecs);
    for (Eigen::Index r = 0; r < bHS.size(); ++r) EXPECT_EQ(bECS[r], bHS[r]) << r;
}

TEST(ErrorCompensatingSource, isTheHigherOrderSourceWhereTheStepStartsAtTheReferenceDensity)
{
    // n^n = n0 inside an unsqueezed lattice: alpha1 = 0 and n^n - n0 = 0 although the step
    // starts expanding. At the rim n^n < n0 and the expansion makes it worse: there the two
    // terms add up to -2 rho/(n0 dt) eps rate (eps = (n^n - n0)/n0 and rate = (Dn/Dt)^n, both
    // negative), a negative source that pulls the particles together
    Block s(1.0);
    pressure::HigherOrderSourceKhayyerGotoh2009 hs(rho, s.kernel);
    pressure::ErrorCompensatingSourceKhayyerGotoh2011 ecs(rho, s.kernel);
    s.converge(-0.5);
    ecs.startOfStep(s.particles, s.list, s.weights);
    scalarField rate;
    operators::numberDensityRate(s.particles, s.list, s.kernel.weight(), s.kernel.reNumberDensity(),
                                 s.particles.velocity, rate);
    s.converge(0.2);
    const pressure::VectorX bHS = s.source(hs), bECS = s.source(ecs);
    const scalar n0 = s.kernel.n0();
    for (std::size_t i = 0; i < s.particles.size(); ++i)
    {
        const auto r = static_cast<Eigen::Index>(i);
        if (s.interior(i))
        {
            EXPECT_NEAR(bECS[r], bHS[r], 1e-9 * std::abs(bHS[r])) << i;
            continue;
        }
        const scalar eps = (s.particles.numberDensity[i] - n0) / n0;
        ASSERT_LT(eps, -0.005) << i;
        ASSERT_LT(rate[i], 0) << i;
        const scalar added = 2 * rho / (n0 * dt) * eps * rate[i];
        EXPECT_NEAR(bECS[r] - bHS[r], -std::abs(added), 1e-9 * std::abs(added)) << i;
        EXPECT_GT(std::abs(added), 0.01 * std::abs(bHS[r])) << i;
    }
}

namespace {

/// Both terms of the error-compensating source with their dynamic coefficients, on a lattice
/// (Block or Block3) squeezed to spacing 0.98 L0, the step starting at contraction rate cn,
/// predicted at rate cStar. Inside, by hand, with S = sum_j re/r_j (contractionSum) over the
/// N neighbours inside re (the weight re/r - 1 gives n^n = S - N):
///   (Dn/Dt)^n = cn S,   (Dn/Dt)* = cStar S
///   b = rho/(n0 dt) cStar S + alpha1 rho/(n0 dt) cn S + alpha2 rho/dt^2 (n^n - n0)/n0
///   alpha1 = |n^n - n0|/n0,   alpha2 = |dt/n0 cn S|
/// Compressed and still contracting (cn > 0), the terms add up to 2 rho/(n0 dt) eps cn S;
/// compressed and expanding back (cn < 0), they cancel: the source is the HS alone. alpha1
/// and alpha2 are checked against their sizes, and the interior particles counted.
template <class Lattice>
void expectBothTermsAdd(scalar S, int neighbours, int interiorParticles, scalar alpha1Size,
                        scalar alpha2Size)
{
    for (const scalar cn : {0.5, -0.5})
    {
        Lattice s(0.98);
        const scalar n0 = s.kernel.n0(), cStar = 0.3;
        const scalar nStart = S - neighbours, eps = (nStart - n0) / n0;
        const scalar alpha1 = std::abs(eps), alpha2 = std::abs(dt / n0 * cn * S);
        const scalar hs = rho / (n0 * dt) * cStar * S;
        const scalar expected =
            hs + alpha1 * rho / (n0 * dt) * cn * S + alpha2 * rho / (dt * dt) * eps;
        EXPECT_NEAR(expected, cn > 0 ? hs + 2 * rho / (n0 * dt) * eps * cn * S : hs, 1e-12 * hs);
        pressure::ErrorCompensatingSourceKhayyerGotoh2011 ecs(rho, s.kernel);
        s.converge(cn);
        ecs.startOfStep(s.particles, s.list, s.weights);
        s.converge(cStar);
        const pressure::VectorX b = s.source(ecs);
        int interior = 0;
        for (std::size_t i = 0; i < s.particles.size(); ++i)
            if (s.interior(i))
            {
                ++interior;
                EXPECT_NEAR(s.particles.numberDensity[i], nStart, 1e-12 * nStart);
                EXPECT_NEAR(b[static_cast<Eigen::Index>(i)], expected, 1e-9 * std::abs(expected))
                    << "cn " << cn << " particle " << i;
            }
        EXPECT_EQ(interior, interiorParticles);
        EXPECT_NEAR(alpha1, alpha1Size, 1e-5);
        EXPECT_NEAR(alpha2, alpha2Size, 1e-7);
    }
}

} // namespace

TEST(ErrorCompensatingSource, addsBothTermsWithTheirDynamicCoefficients)
{
    // 12 neighbours; the 2 % squeeze puts n^n 5.8 % above n0, the step starts
    // changing n by 0.14 % per dt (alpha2); 8 x 8 interior particles
    expectBothTermsAdd<Block>(contractionSum(0.98), 12, 64, 0.05786, 1.4464e-3);
}

TEST(ErrorCompensatingSource, needsTheStartOfTheStep)
{
    Block s(1.0);
    pressure::ErrorCompensatingSourceKhayyerGotoh2011 ecs(rho, s.kernel);
    try
    {
        s.source(ecs);
        ADD_FAILURE() << "no error";
    }
    catch (const FatalError& e)
    {
        EXPECT_EQ(std::string(e.what()), "PPE source KhayyerGotoh2011: the state at the start of "
                                         "the step was not recorded (startOfStep)");
    }
}

TEST(KhayyerGotohSources, takeTheirRelaxationFromTheirCoeffs)
{
    // c multiplies the whole source; eq. 4's relaxation in pressure { } is not theirs
    Block s(0.98);
    s.converge(0.5);
    for (const std::string word : {"KhayyerGotoh2009", "KhayyerGotoh2011"})
    {
        const io::Dictionary published = io::Dictionary::parse(
            "source " + word + ";\n", "system/mpsSolution", "pressure");
        const io::Dictionary relaxed = io::Dictionary::parse(
            "source " + word + ";\nrelaxation 0.2;\n" + word + "Coeffs { relaxation 0.7; }\n",
            "system/mpsSolution", "pressure");
        const auto one = pressure::pressureSources().select(published, "source", s.kernel, rho);
        testing::internal::CaptureStderr();
        const auto seven = pressure::pressureSources().select(relaxed, "source", s.kernel, rho);
        EXPECT_EQ(testing::internal::GetCapturedStderr(),
                  "\n--> WARNING: relaxation is eq. 4's and not used by the PPE source " + word +
                      "; its own is relaxation in " + word +
                      "Coeffs (default 1, as published; docs/method.md)\n    file: "
                      "system/mpsSolution, line 2\n\n");
        EXPECT_EQ(seven->name(), word);
        one->startOfStep(s.particles, s.list, s.weights);
        seven->startOfStep(s.particles, s.list, s.weights);
        const pressure::VectorX b1 = s.source(*one), b7 = s.source(*seven);
        for (Eigen::Index r = 0; r < b1.size(); ++r)
            EXPECT_NEAR(b7[r], 0.7 * b1[r], 1e-12 * std::abs(b1[r])) << word << " " << r;
    }
    const io::Dictionary bad = io::Dictionary::parse(
        "source KhayyerGotoh2009;\nKhayyerGotoh2009Coeffs\n{\n    relaxation 1.5;\n}\n",
        "system/mpsSolution", "pressure");
    try
    {
        pressure::pressureSources().select(bad, "source", s.kernel, rho);
        ADD_FAILURE() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.message(), "pressure relaxation must be in (0, 1]");
        EXPECT_EQ(e.line(), 4);
    }
}

// The same sources in 3-D: an 8 x 8 x 8 lattice and the 3-D Koshizuka-Oka kernel (re = 2.1 L0,
// n0 = 14.4186), the 4 x 4 x 4 particles at least 2 sites from every face having their 32
// neighbours inside re: 6 at a, 12 at sqrt2 a, 8 at sqrt3 a and 6 at 2 a (a L0 the spacing).

namespace {

constexpr int n3 = 8;

/// An n3 x n3 x n3 lattice of spacing a L0 with its 3-D neighbours, weights and number
/// density, and a row for every particle.
struct Block3
{
    ParticleSet particles;
    kernel::Kernel kernel{std::make_unique<kernel::KoshizukaOkaWeight>(), 2.1 * L0, 2.1 * L0,
                          2.1 * L0, L0, 3};
    NeighbourList list;
    kernel::PairWeights weights;
    std::vector<int> rows;
    const Vector centre{0.035, 0.035, 0.035};

    explicit Block3(scalar a)
        : particles(test::lattice3(n3, n3, n3, a * L0)), rows(particles.size())
    {
        CellList(3).build(particles, kernel.maxRadius(), list);
        kernel.weigh(list, weights);
        operators::numberDensity(particles, list, weights.numberDensity, particles.numberDensity);
        std::iota(rows.begin(), rows.end(), 0);
    }
    /// v = A (r - centre) + v0.
    void linear(const Eigen::Matrix3d& A, const Vector& v0 = Vector::Zero())
    {
        for (std::size_t i = 0; i < particles.size(); ++i)
            particles.velocity[i] = A * (particles.position[i] - centre) + v0;
    }
    /// v = -c (r - centre): uniform contraction at rate c (expansion for c < 0).
    void converge(scalar c) { linear(-c * Eigen::Matrix3d::Identity()); }
    pressure::VectorX source(pressure::PressureSource& s)
    {
        pressure::VectorX b;
        s.compute(particles, list, weights, rows, dt, b);
        return b;
    }
    bool interior(std::size_t i) const
    {
        return test::interior3(static_cast<int>(i), n3, n3, n3, 2);
    }
};

/// S = sum_j re/r_j over the 32 neighbours inside 2.1 L0 of a cubic lattice of spacing a L0:
/// 2.1/a (6 + 12/sqrt2 + 8/sqrt3 + 6/2).
scalar contractionSum3(scalar a)
{
    return 2.1 / a * (6 + 12 / std::sqrt(2.0) + 8 / std::sqrt(3.0) + 3);
}

} // namespace

TEST(HigherOrderSource3D, linearVelocityGivesMinusItsTraceTimesTheLatticeSumOverThree)
{
    // u = A (r - c) + v0, so u_ij = A r_ij and, with dw/dr = -re/r^2 (Koshizuka-Oka),
    //   Dn/Dt = -sum_j re (r_ij . A r_ij)/r^3 = -sum_ab A_ab sum_j re x_a x_b / r^3.
    // The interior neighbourhood is the cube's: odd in each coordinate, symmetric under their
    // permutations, so sum_j x_a x_b f(r) = delta_ab/3 sum_j r^2 f(r) and
    //   Dn/Dt = -tr(A)/3 sum_j re/r = -tr(A) S/3,   b = rho/(n0 dt) (-tr(A) S/3).
    // A divergence-free field (tr A = 0: shear, rotation) and a translation give b = 0.
    Block3 s(1.0);
    Eigen::Matrix3d A;
    A << 0.3, 0.7, -0.2, //
        0.1, -0.5, 0.4,  //
        0.6, 0.2, 0.9;
    const Eigen::Matrix3d traceless = A - A.trace() / 3 * Eigen::Matrix3d::Identity();
    const Vector v0(0.2, -0.1, 0.3);
    pressure::HigherOrderSourceKhayyerGotoh2009 hs(rho, s.kernel);
    const scalar n0 = s.kernel.n0(), S = contractionSum3(1.0);
    EXPECT_NEAR(n0, 14.41858, 1e-5);
    EXPECT_NEAR(S, 46.41858, 1e-5);
    s.linear(A, v0);
    const pressure::VectorX b = s.source(hs);
    s.linear(traceless, v0);
    const pressure::VectorX b0 = s.source(hs);
    const scalar expected = -rho / (n0 * dt) * A.trace() * S / 3; // tr A = 0.7: compression < 0
    int interior = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i)
    {
        if (!s.interior(i)) continue;
        ++interior;
        const auto r = static_cast<Eigen::Index>(i);
        EXPECT_NEAR(b[r], expected, 1e-9 * std::abs(expected)) << i;
        EXPECT_NEAR(b0[r], 0, 1e-9 * std::abs(expected)) << i;
    }
    EXPECT_EQ(interior, 64);
    // against the projection's -rho/dt div v = -rho/dt tr A: S/(3 n0) = 1.0731 times larger
    // in 3-D (2-D: S/(2 n0) = 1.4175, the test above)
    EXPECT_NEAR(expected / (-rho / dt * A.trace()), 1.0731, 1e-4);
}

TEST(HigherOrderSource3D, isZeroAtRestAndResistsConvergingFlowThroughThePressureEquation)
{
    Block3 squeezed(0.98); // n > n0 inside, which eq. 4 would push apart
    pressure::HigherOrderSourceKhayyerGotoh2009 hs0(rho, squeezed.kernel);
    const pressure::VectorX b = squeezed.source(hs0);
    for (Eigen::Index r = 0; r < b.size(); ++r) EXPECT_EQ(b[r], 0.0) << r;
    const int middle = (4 * n3 + 4) * n3 + 4;
    EXPECT_NEAR(squeezed.particles.numberDensity[middle], contractionSum3(0.98) - 32, 1e-12);
    EXPECT_GT(squeezed.particles.numberDensity[middle], 1.06 * squeezed.kernel.n0());

    expectConvergingFlowRaisesThePressure<Block3>();
}

TEST(ErrorCompensatingSource3D, itsTermsVanishOnALatticeAtRestAndWhereTheStepStartsAtN0)
{
    // at rest (v^n = 0 on the squeezed lattice, n^n 6.6 % above n0): (Dn/Dt)^n = 0, so alpha2 = 0
    // and the alpha1 term is 0; the ECS is the HS of the predicted velocity, bit for bit.
    // Unsqueezed (n^n = n0 inside) and starting to expand: alpha1 = 0 and n^n - n0 = 0 inside
    for (const scalar a : {0.98, 1.0})
    {
        Block3 s(a);
        pressure::HigherOrderSourceKhayyerGotoh2009 hs(rho, s.kernel);
        pressure::ErrorCompensatingSourceKhayyerGotoh2011 ecs(rho, s.kernel);
        if (a == 1.0) s.converge(-0.5);
        ecs.startOfStep(s.particles, s.list, s.weights);
        s.converge(0.3);
        const pressure::VectorX bHS = s.source(hs), bECS = s.source(ecs);
        for (std::size_t i = 0; i < s.particles.size(); ++i)
        {
            const auto r = static_cast<Eigen::Index>(i);
            if (a == 0.98)
            {
                EXPECT_EQ(bECS[r], bHS[r]) << i;
            }
            else if (s.interior(i))
            {
                EXPECT_NEAR(s.particles.numberDensity[i], s.kernel.n0(), 1e-12 * s.kernel.n0());
                EXPECT_NEAR(bECS[r], bHS[r], 1e-9 * std::abs(bHS[r])) << i;
            }
        }
    }
}

TEST(ErrorCompensatingSource3D, addsBothTermsWithTheirDynamicCoefficients)
{
    // the 2-D test's hand sums with the 3-D lattice, 32 neighbours; the 2 %
    // squeeze puts n^n 6.57 % above n0 (2-D: 5.79 %), the step starts changing n by 0.164 %
    // per dt (2-D: 0.145 %); 4 x 4 x 4 interior particles
    expectBothTermsAdd<Block3>(contractionSum3(0.98), 32, 64, 0.06570, 1.6425e-3);
}
