// Particle shifting: no shift on a regular lattice, a displaced particle moved back towards
// its lattice site, surface particles and velocities left alone, the per-step limit; in 3-D
// the lattice and a displaced particle, a vertical concentration gradient, and the top face.

#include "../TestLattice.hpp"
#include "kernel/KoshizukaOkaWeight.hpp"
#include "kernel/Kernel.hpp"
#include "neighbours/CellList.hpp"
#include "shifting/ShiftingLind2012.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace mps;

namespace {
constexpr scalar L0 = 0.01;
constexpr int n = 12;

const kernel::Kernel& kernel()
{
    static const kernel::Kernel k(std::make_unique<kernel::KoshizukaOkaWeight>(), 2.1 * L0,
                                  2.1 * L0, 2.1 * L0, L0, 2);
    return k;
}

/// Shift every fluid particle of p once; returns the shifts.
vectorField shiftOnce(ParticleSet& p, scalar coefficient = 0.1, scalar maxShift = 0.1)
{
    NeighbourList list;
    CellList(2).build(p, 2.1 * L0, list);
    kernel::PairWeights w;
    kernel().weigh(list, w);
    shifting::ShiftingLind2012 shifting(coefficient, maxShift, L0);
    shifting.shift(p, list, w.gradient, kernel());
    return shifting.lastShift();
}

int centre() { return (n / 2) * n + n / 2; }
} // namespace

TEST(ParticleShifting, regularLatticeInteriorDoesNotMove)
{
    ParticleSet p = test::lattice(n, n, L0);
    const auto shift = shiftOnce(p);
    for (int k = 0; k < n * n; ++k)
        if (test::interior(k, n, n, 3))
        {
            EXPECT_LT(shift[k].norm(), 1e-12 * L0) << k;
        }
}

TEST(ParticleShifting, displacedParticleMovesBackTowardsItsSite)
{
    ParticleSet p = test::lattice(n, n, L0);
    const Vector site = p.position[centre()];
    p.position[centre()] += Vector(0.2 * L0, 0.1 * L0, 0);
    const scalar before = (p.position[centre()] - site).norm();
    const auto shift = shiftOnce(p);
    const scalar after = (p.position[centre()] - site).norm();
    EXPECT_LT(after, before);
    EXPECT_LT(shift[centre()].dot(Vector(0.2, 0.1, 0)), 0) << "shift away from the crowded side";
}

TEST(ParticleShifting, surfaceParticlesAndVelocitiesAreLeftAlone)
{
    ParticleSet p = test::lattice(n, n, L0);
    for (auto& v : p.velocity) v = Vector(1, -2, 0);
    // the lattice rim is lopsided (neighbours on one side): flagged as surface, not moved
    for (int k = 0; k < n * n; ++k) p.freeSurface[k] = !test::interior(k, n, n, 1);
    const ParticleSet before = p;
    shiftOnce(p);
    for (int k = 0; k < n * n; ++k)
    {
        EXPECT_EQ(p.velocity[k], before.velocity[k]);
        if (p.freeSurface[k])
        {
            EXPECT_EQ(p.position[k], before.position[k]) << k;
        }
    }
    // the row below the rim is lopsided too (nothing two spacings up) but is not pushed
    // towards the surface: only along it
    const int belowTop = (n - 2) * n + n / 2;
    EXPECT_NEAR(p.position[belowTop].y(), before.position[belowTop].y(), 1e-12 * L0);
}

TEST(ParticleShifting, nearTheSurfaceOnlyTangentialShifts)
{
    ParticleSet p = test::lattice(n, n, L0);
    for (int k = 0; k < n * n; ++k) p.freeSurface[k] = !test::interior(k, n, n, 1);
    const int belowTop = (n - 2) * n + n / 2;
    const Vector site = p.position[belowTop];
    p.position[belowTop] += Vector(0.2 * L0, 0, 0);  // along the surface
    const auto shift = shiftOnce(p);
    EXPECT_LT(shift[belowTop].x(), 0) << "back towards its site";
    EXPECT_LT((p.position[belowTop] - site).norm(), 0.2 * L0);
    // the rim's normals tilt a little with the displaced neighbour: mostly along the
    // surface, and never towards it
    EXPECT_LE(shift[belowTop].y(), 0) << "towards the surface";
    EXPECT_LT(std::abs(shift[belowTop].y()), 0.1 * std::abs(shift[belowTop].x()));
}

TEST(ParticleShifting, shiftIsLimitedPerStep)
{
    ParticleSet p = test::lattice(n, n, L0);
    p.position[centre()] += Vector(0.45 * L0, 0, 0);  // nearly on its neighbour
    const auto shift = shiftOnce(p, 10.0, 0.05);
    for (const auto& d : shift) EXPECT_LE(d.norm(), 0.05 * L0 * (1 + 1e-12));
    EXPECT_NEAR(shift[centre()].norm(), 0.05 * L0, 1e-12 * L0);
}

TEST(ParticleShifting3D, latticeInteriorStaysAndADisplacedParticleMovesBack)
{
    static const kernel::Kernel k3(std::make_unique<kernel::KoshizukaOkaWeight>(), 2.1 * L0,
                                   2.1 * L0, 2.1 * L0, L0, 3);
    const int m = 9;
    auto shift3 = [&](ParticleSet& p) {
        NeighbourList list;
        CellList(3).build(p, 2.1 * L0, list);
        kernel::PairWeights w;
        k3.weigh(list, w);
        shifting::ShiftingLind2012 shifting(0.1, 0.1, L0);
        shifting.shift(p, list, w.gradient, k3);
        return shifting.lastShift();
    };
    ParticleSet p = test::lattice3(m, m, m, L0);
    const auto still = shift3(p);
    for (int k = 0; k < m * m * m; ++k)
        if (test::interior3(k, m, m, m, 3))
        {
            EXPECT_LT(still[k].norm(), 1e-12 * L0) << k;
        }
    ParticleSet q = test::lattice3(m, m, m, L0);
    const int middle = (4 * m + 4) * m + 4;
    const Vector site = q.position[middle];
    q.position[middle] += Vector(0.1 * L0, -0.1 * L0, 0.2 * L0);
    const scalar before = (q.position[middle] - site).norm();
    const auto moved = shift3(q);
    EXPECT_LT((q.position[middle] - site).norm(), before);
    EXPECT_LT(moved[middle].z(), 0) << "back down towards its site";
}

namespace {

const kernel::Kernel& kernel3()
{
    static const kernel::Kernel k(std::make_unique<kernel::KoshizukaOkaWeight>(), 2.1 * L0,
                                  2.1 * L0, 2.1 * L0, L0, 3);
    return k;
}

/// Shift every fluid particle of a 3-D arrangement once; returns the shifts.
vectorField shiftOnce3(ParticleSet& p)
{
    NeighbourList list;
    CellList(3).build(p, 2.1 * L0, list);
    kernel::PairWeights w;
    kernel3().weigh(list, w);
    shifting::ShiftingLind2012 shifting(0.1, 0.1, L0);
    shifting.shift(p, list, w.gradient, kernel3());
    return shifting.lastShift();
}

} // namespace

TEST(ParticleShifting3D, aVerticalConcentrationGradientShiftsUpTowardsTheSparserLayers)
{
    // a 9 x 9 x 9 lattice whose layer spacing grows upwards, 1 % per layer: z_k = L0 (k +
    // 0.005 k^2). Inside, each particle's neighbours above are farther than those below, the
    // concentration falls upwards, and the shift is up, with no horizontal part (the layers
    // are symmetric in x and y)
    const int m = 9;
    ParticleSet p = test::lattice3(m, m, m, L0);
    for (auto& r : p.position)
    {
        const scalar k = r.z() / L0;
        r.z() = L0 * (k + 0.005 * k * k);
    }
    const auto shift = shiftOnce3(p);
    int inside = 0;
    for (int k = 0; k < m * m * m; ++k)
        if (test::interior3(k, m, m, m, 3))
        {
            ++inside;
            EXPECT_GT(shift[k].z(), 1e-4 * L0) << k;
            EXPECT_LT(shift[k].head<2>().norm(), 1e-12 * L0) << k;
        }
    EXPECT_EQ(inside, 27);
}

TEST(ParticleShifting3D, surfaceLeftAloneAndBelowItOnlyAlongTheSurface)
{
    // the top face of a 9 x 9 x 9 block flagged as free surface: its particles are not moved;
    // a particle of the layer below, displaced along the surface by (0.2, 0.1, 0) L0, is moved
    // back along it and not towards the surface
    const int m = 9;
    ParticleSet p = test::lattice3(m, m, m, L0);
    for (int k = 0; k < m * m * m; ++k) p.freeSurface[k] = k / (m * m) == m - 1;
    const int belowTop = ((m - 2) * m + 4) * m + 4;
    const Vector site = p.position[belowTop], displacement(0.2 * L0, 0.1 * L0, 0);
    p.position[belowTop] += displacement;
    const ParticleSet before = p;
    const auto shift = shiftOnce3(p);
    for (int k = 0; k < m * m * m; ++k)
        if (p.freeSurface[k])
        {
            EXPECT_EQ(p.position[k], before.position[k]) << k;
        }
    EXPECT_LT(shift[belowTop].dot(displacement), 0) << "back towards its site";
    EXPECT_LT((p.position[belowTop] - site).norm(), displacement.norm());
    EXPECT_LE(shift[belowTop].z(), 0) << "towards the surface";
    EXPECT_LT(std::abs(shift[belowTop].z()), 0.1 * shift[belowTop].head<2>().norm());
}
