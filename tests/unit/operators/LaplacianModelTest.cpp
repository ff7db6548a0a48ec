// Laplacian models against |r|^2 (Laplacian 2d) and a quadratic field on a regular and a
// jittered lattice, next to a wall and at a free surface: eq. (10) (KoshizukaOka1996) and the
// higher-order Laplacian (KhayyerGotoh2010), their errors printed; the PPE matrix assembled from
// the chosen model's pair coefficients.

#include "OperatorCases.hpp"
#include "freeSurface/NumberDensitySurface.hpp"
#include "kernel/LinearWeight.hpp"
#include "operators/LaplacianKhayyerGotoh2010.hpp"
#include "operators/LaplacianKoshizukaOka1996.hpp"
#include "operators/Operators.hpp"
#include "pressure/NumberDensitySource.hpp"
#include "pressure/PCGSolver.hpp"
#include "pressure/PressureEquation.hpp"

#include <gtest/gtest.h>

#include <iostream>

using namespace mps;

namespace {

/// 3x^2 + xy + y^2 + 2x - y: Laplacian 8.
scalar quadratic(const Vector& r)
{
    return 3 * r.x() * r.x() + r.x() * r.y() + r.y() * r.y() + 2 * r.x() - r.y();
}

/// One model's errors on one arrangement:
///   centred   |r - r_i|^2 at each i (Laplacian 2d = 4): relative error, the second moment
///   linear    7 + 3x - 2y (Laplacian 0): |lap| L0/|slope|, the first moment
///   quadratic the field above (Laplacian 8; slope up to 3.5 /m at 0.15 m): relative error
struct Errors
{
    test::ErrorStats centred, linear, quadratic;
};

Errors errorsOf(operators::LaplacianModel& model, const test::OperatorCase& c, scalar scale = 1)
{
    Errors e;
    const std::vector<scalar>& K = model.pairWeights(c.list, c.weights);
    e.centred = test::errorStats(c.tested, [&](int i) {
        scalar sum = 0;
        for (std::size_t k = c.list.begin(i); k < c.list.end(i); ++k)
            if (c.particles.hasPressure(c.list.index[k]))
                sum += c.list.distance[k] * c.list.distance[k] * K[k];
        return (model.coefficient() * sum / scale - 4) / 4;
    });
    scalarField linear(c.particles.size()), q(c.particles.size()), lap;
    for (std::size_t i = 0; i < q.size(); ++i)
    {
        linear[i] = 7 + 3 * c.particles.position[i].x() - 2 * c.particles.position[i].y();
        q[i] = quadratic(c.particles.position[i]);
    }
    model.laplacian(c.particles, c.list, c.weights, linear, lap);
    e.linear = test::errorStats(c.tested,
                                [&](int k) { return lap[k] * test::caseL0 / std::sqrt(13.0); });
    model.laplacian(c.particles, c.list, c.weights, q, lap);
    e.quadratic = test::errorStats(c.tested, [&](int k) { return (lap[k] - 8) / 8; });
    return e;
}

/// HL's lattice value of the Laplacian of |r|^2 over 2d: sum_j K_ij r_ij^2 / (2d n0) over a
/// full lattice of spacing 1 with re = 2.1 (K = (5 - d) re/r^3).
scalar hlLatticeRatio(int d)
{
    const scalar re = 2.1;
    scalar sumKr2 = 0, n0 = 0;
    const int m = 3;
    for (int i = -m; i <= m; ++i)
        for (int j = -m; j <= m; ++j)
            for (int k = (d == 3 ? -m : 0); k <= (d == 3 ? m : 0); ++k)
            {
                const scalar r = std::sqrt(scalar(i * i + j * j + k * k));
                if (r == 0 || r >= re) continue;
                sumKr2 += (5 - d) * re / (r * r * r) * r * r;
                n0 += re / r - 1;
            }
    return sumKr2 / (2 * d * n0);
}

/// Both models' errors on one arrangement, printed; hlScaled: HL divided by its lattice factor.
struct Comparison
{
    Errors eq10, hl, hlScaled;
};

std::ostream& operator<<(std::ostream& os, const test::ErrorStats& s)
{
    return os << s.max << " / " << s.rms;
}

Comparison compare(const test::OperatorCase& c, const char* where)
{
    operators::LaplacianKoshizukaOka1996 eq10(c.kernel);
    operators::LaplacianKhayyerGotoh2010 hl(c.kernel);
    const Comparison r{errorsOf(eq10, c), errorsOf(hl, c), errorsOf(hl, c, hlLatticeRatio(2))};
    std::cout << "[ numbers  ] Laplacian, " << where << ": max / RMS"
              << "\n    |r - r_i|^2 (relative): eq. 10 " << r.eq10.centred << ", HL "
              << r.hl.centred << " (HL / its lattice factor " << r.hlScaled.centred << ")"
              << "\n    linear (|lap| L0/|slope|): eq. 10 " << r.eq10.linear << ", HL "
              << r.hl.linear << "\n    quadratic (relative):   eq. 10 " << r.eq10.quadratic
              << ", HL " << r.hl.quadratic << std::endl;
    return r;
}

} // namespace

TEST(LaplacianKoshizukaOka1996, isEq10BitForBit)
{
    const test::OperatorCase c = test::jitteredBlock(0.1);
    operators::LaplacianKoshizukaOka1996 model(c.kernel);
    scalarField phi(c.particles.size()), lapModel, lapEq10;
    vectorField u(c.particles.size()), uModel, uEq10;
    for (std::size_t i = 0; i < phi.size(); ++i)
    {
        phi[i] = quadratic(c.particles.position[i]);
        u[i] = Vector(phi[i], std::cos(30 * c.particles.position[i].y()), 0);
    }
    model.laplacian(c.particles, c.list, c.weights, phi, lapModel);
    model.laplacian(c.particles, c.list, c.weights, u, uModel);
    operators::laplacian(c.particles, c.list, c.weights.laplacian, phi, c.kernel.n0Laplacian(),
                         c.kernel.lambda(), 2, lapEq10);
    operators::laplacian(c.particles, c.list, c.weights.laplacian, u, c.kernel.n0Laplacian(),
                         c.kernel.lambda(), 2, uEq10);
    EXPECT_EQ(lapModel, lapEq10);
    EXPECT_EQ(uModel, uEq10);
    // the PPE's pair coefficient a_ij = c K_ij is eq. (10)'s 2d/(lambda n0) w_ij
    const std::vector<scalar>& K = model.pairWeights(c.list, c.weights);
    for (std::size_t k = 0; k < c.list.pairs(); ++k)
        EXPECT_EQ(model.coefficient() * K[k],
                  2.0 * 2 / (c.kernel.lambda() * c.kernel.n0Laplacian()) * c.weights.laplacian[k]);
}

TEST(LaplacianKhayyerGotoh2010, pairWeightIsFiveMinusDTimesReOverRCubed)
{
    for (int d : {2, 3})
    {
        ParticleSet p;
        p.add(Vector(0, 0, 0), ParticleType::fluid, 0);
        p.add(Vector(test::caseL0, 0, 0), ParticleType::fluid, 1);
        p.add(Vector(0, 1.5 * test::caseL0, 0), ParticleType::fluid, 2);
        p.add(d == 3 ? Vector(0, 0, -2.05 * test::caseL0) : Vector(-1.2, -1.3, 0) * test::caseL0,
              ParticleType::fluid, 3);
        p.add(Vector(2.2 * test::caseL0, 0, 0), ParticleType::fluid, 4); // beyond re
        const test::OperatorCase c(p, d);
        operators::LaplacianKhayyerGotoh2010 hl(c.kernel);
        EXPECT_DOUBLE_EQ(hl.coefficient(), 1 / c.kernel.n0Laplacian());
        const std::vector<scalar>& K = hl.pairWeights(c.list, c.weights);
        const scalar re = 2.1 * test::caseL0;
        for (std::size_t k = c.list.begin(0); k < c.list.end(0); ++k)
        {
            const scalar r = c.list.distance[k];
            EXPECT_DOUBLE_EQ(K[k], r < re ? (5 - d) * re / (r * r * r) : 0.0) << d << " " << r;
        }
    }
}

TEST(LaplacianKhayyerGotoh2010, needsTheKoshizukaOkaKernel)
{
    const kernel::Kernel linear(std::make_unique<kernel::LinearWeight>(), 0.021, 0.021, 0.021,
                                0.01, 2);
    try
    {
        operators::LaplacianKhayyerGotoh2010 hl(linear);
        FAIL() << "no error for the linear kernel";
    }
    catch (const FatalError& e)
    {
        EXPECT_STREQ(e.what(), "the Laplacian model KhayyerGotoh2010 is derived for the kernel "
                               "koshizukaOka (w = re/r - 1), not linear");
    }
}

TEST(LaplacianModels, regularLattice)
{
    // eq. (10) is exact inside (lambda is the lattice's second moment); HL is off by its
    // lattice normalisation sum_j K r^2 / (2d n0), the same factor for every quadratic field
    const Comparison r = compare(test::jitteredBlock(0), "regular lattice, interior");
    EXPECT_LT(r.eq10.centred.max, 1e-12);
    EXPECT_LT(r.eq10.linear.max, 1e-12);
    EXPECT_LT(r.eq10.quadratic.max, 1e-9);
    const scalar ratio = hlLatticeRatio(2);
    std::cout << "[ numbers  ] HL / exact on the lattice (re = 2.1 L0): 2-D " << ratio << ", 3-D "
              << hlLatticeRatio(3) << std::endl;
    EXPECT_NEAR(ratio, 2.126, 1e-3);
    EXPECT_NEAR(hlLatticeRatio(3), 1.073, 1e-3);
    EXPECT_NEAR(r.hl.centred.max, ratio - 1, 1e-12);
    EXPECT_NEAR(r.hl.centred.rms, ratio - 1, 1e-12);
    EXPECT_LT(r.hl.linear.max, 1e-12);
    EXPECT_NEAR(r.hl.quadratic.max, ratio - 1, 1e-9);
}

TEST(LaplacianModels, jitteredLattice)
{
    const Comparison r = compare(test::jitteredBlock(0.1), "jittered lattice (0.1 L0), interior");
    // eq. (10): measured 0.059 largest, 0.024 RMS relative error from 2d (docs/method.md),
    // bounded at about twice; but a linear field gets a Laplacian of the order of its slope/L0
    // (zeroth-order inconsistency); HL: its lattice factor plus a larger scatter
    EXPECT_LT(r.eq10.centred.max, 0.12);
    EXPECT_LT(r.eq10.centred.rms, 0.05);
    EXPECT_GT(r.eq10.linear.rms, 0.1);
    EXPECT_GT(r.hl.centred.rms, r.eq10.centred.rms);
    EXPECT_GT(r.hl.linear.rms, r.eq10.linear.rms);
}

TEST(LaplacianModels, nextToAWall)
{
    const Comparison r =
        compare(test::blockOnAWall(0.1), "jittered block on a wall, two rows above it");
    // eq. (10): measured 0.044 largest, 0.024 RMS (docs/method.md), bounded at about twice
    EXPECT_LT(r.eq10.centred.max, 0.09);
    EXPECT_LT(r.eq10.centred.rms, 0.05);
    EXPECT_GT(r.hl.centred.rms, r.eq10.centred.rms);
}

TEST(LaplacianModels, atAFreeSurface)
{
    // the missing neighbours above: both models lose the second moment there (the PPE has
    // p = 0 on the surface row)
    const Comparison r =
        compare(test::blockFreeSurface(0.1), "jittered block, free surface and the row below");
    EXPECT_GT(r.eq10.centred.max, 0.3);
    EXPECT_GT(r.hl.centred.max, 0.3);
}

TEST(LaplacianKhayyerGotoh2010, isThePPEMatrix)
{
    // a 12 x 12 block squeezed by 2 %: A_rr = sum_j c K_ij, A_rs = -c K_ij for unknown j
    test::OperatorCase c(test::lattice(12, 12, 0.98 * test::caseL0, 0.02, 3));
    operators::numberDensity(c.particles, c.list, c.weights.numberDensity,
                             c.particles.numberDensity);
    freeSurface::NumberDensitySurface(0.97, c.kernel.n0())
        .detect(c.particles, c.list, c.particles.numberDensity, c.particles.freeSurface);
    operators::LaplacianKhayyerGotoh2010 hl(c.kernel);
    pressure::DICPCGSolver solver(1e-12, 1000);
    pressure::NumberDensitySource source(1.0, 1000.0, c.kernel.n0());
    pressure::PressureEquation ppe(c.kernel, false, solver, source, &hl);
    ppe.assemble(c.particles, c.list, c.weights, 1e-3);
    const pressure::SparseMatrix& A = ppe.matrix();
    const std::vector<int>& rows = ppe.particleOfRow();
    ASSERT_GT(rows.size(), 20u);
    std::vector<int> rowOf(c.particles.size(), -1);
    for (std::size_t r = 0; r < rows.size(); ++r) rowOf[rows[r]] = static_cast<int>(r);
    const std::vector<scalar> K = hl.pairWeights(c.list, c.weights);
    for (std::size_t r = 0; r < rows.size(); ++r)
    {
        const int i = rows[r];
        scalar diagonal = 0;
        for (std::size_t k = c.list.begin(i); k < c.list.end(i); ++k)
        {
            const scalar a = hl.coefficient() * K[k];
            diagonal += a;
            const int s = rowOf[c.list.index[k]];
            if (s >= 0)
            {
                EXPECT_DOUBLE_EQ(A.coeff(r, s), -a);
            }
        }
        EXPECT_NEAR(A.coeff(r, r), diagonal, 1e-12 * diagonal);
    }
}

TEST(LaplacianModels3D, laplacianOfRadiusSquaredOnA3DLattice)
{
    // eq. (10): 2d = 6 exactly inside; HL: 6 times its 3-D lattice factor (1.073)
    const test::OperatorCase c = test::jitteredBlock3(0);
    operators::LaplacianKoshizukaOka1996 eq10(c.kernel);
    operators::LaplacianKhayyerGotoh2010 hl(c.kernel);
    const Vector centre(0.04, 0.04, 0.04);
    scalarField phi(c.particles.size()), lap10, lapHL;
    for (std::size_t i = 0; i < phi.size(); ++i)
        phi[i] = (c.particles.position[i] - centre).squaredNorm();
    eq10.laplacian(c.particles, c.list, c.weights, phi, lap10);
    hl.laplacian(c.particles, c.list, c.weights, phi, lapHL);
    ASSERT_EQ(c.tested.size(), 27u);
    for (int k : c.tested)
    {
        EXPECT_NEAR(lap10[k], 6.0, 1e-9) << k;
        EXPECT_NEAR(lapHL[k], 6.0 * hlLatticeRatio(3), 1e-9) << k;
    }
}
