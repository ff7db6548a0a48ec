// The dummy-particle pressure of Adami et al. 2012 (eq. 27) in a hydrostatic column at rest,
// and the pressure gradient next to the floor with and without the dummies; both in 3-D.

#include "boundaries/WallPressureAdami2012.hpp"
#include "generation/ParticleGenerator.hpp"
#include "generation/ParticleRegions.hpp"
#include "io/TimeDirectory.hpp"
#include "kernel/KoshizukaOkaWeight.hpp"
#include "neighbours/CellList.hpp"
#include "operators/Operators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace fs = std::filesystem;
using namespace mps;

namespace {

constexpr scalar L0 = 0.01, rho = 1000, g = 9.81, width = 0.2, depth = 0.3;
const Vector gravity(0, -g, 0);

/// rho g (depth - y): the pressure at rest, below the surface y = depth.
scalar hydrostatic(const Vector& r) { return rho * g * (depth - r.y()); }

/// A column of water at rest in a tank as deep as the water (one wall layer, two dummy
/// layers), fluid and wall particles at the hydrostatic pressure, dummies at 0.
struct Column
{
    ParticleSet particles;
    kernel::Kernel kernel{std::make_unique<kernel::KoshizukaOkaWeight>(), 2.1 * L0, 2.1 * L0,
                          2.1 * L0, L0, 2};
    NeighbourList list;
    kernel::PairWeights weights;

    Column()
    {
        generation::ParticleGenerator generator(L0, 2);
        generator.addFluidBox("water", Vector::Zero(), Vector(width, depth, 0), Vector::Zero(),
                              true, rho, g);
        generator.addTank("tank", Vector::Zero(), Vector(width, depth, 0), true, 1, 2);
        particles = generator.build();
        for (std::size_t i = 0; i < particles.size(); ++i)
            particles.pressure[i] = particles.hasPressure(i) ? hydrostatic(particles.position[i]) : 0;
        CellList(2).build(particles, kernel.maxRadius(), list);
        kernel.weigh(list, weights);
    }

    /// The pressure gradient of every particle (with or without the dummies).
    vectorField gradient(bool withDummies) const
    {
        vectorField grad;
        operators::gradient(particles, list, weights.gradient, particles.pressure,
                            kernel.n0Gradient(), 2, grad, withDummies);
        return grad;
    }

    /// Fluid particles of the row next to the floor, two or more columns from the side walls.
    bool nextToTheFloor(std::size_t i) const
    {
        const Vector& r = particles.position[i];
        return particles.isFluid(i) && r.y() < L0 && r.x() > 2 * L0 && r.x() < width - 2 * L0;
    }
};

} // namespace

TEST(WallPressureAdami2012, dummiesOfAColumnAtRestCarryRhoGDepth)
{
    Column c;
    boundaries::WallPressureAdami2012(rho, gravity).assign(c.particles, c.list, c.weights.gradient, {});
    int wet = 0, unreached = 0;
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        if (c.particles.type[i] != ParticleType::dummy) continue;
        const Vector& r = c.particles.position[i];
        bool reached = false; // a fluid or wall particle within the gradient's radius
        for (std::size_t j = 0; j < c.particles.size(); ++j)
            reached = reached || (c.particles.hasPressure(j) &&
                                  (c.particles.position[j] - r).norm() < c.kernel.reGradient());
        if (!reached)
        {
            // the three outermost sites of each bottom corner: no source, and beyond the
            // gradient's reach of every fluid particle
            ++unreached;
            EXPECT_EQ(c.particles.pressure[i], 0.0) << r.transpose();
            continue;
        }
        ++wet;
        EXPECT_NEAR(c.particles.pressure[i] / hydrostatic(r), 1.0, 1e-9) << r.transpose();
    }
    EXPECT_EQ(unreached, 6);
    EXPECT_EQ(wet + unreached, c.particles.count(ParticleType::dummy));
}

TEST(WallPressureAdami2012, aDummyWithoutWetNeighboursReadsZero)
{
    Column c;
    // a dry floor: every fluid and wall particle on the free surface, at p = 0
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        c.particles.freeSurface[i] = c.particles.hasPressure(i);
        c.particles.pressure[i] = c.particles.hasPressure(i) ? 0 : 123.0;
    }
    boundaries::WallPressureAdami2012(rho, gravity).assign(c.particles, c.list, c.weights.gradient, {});
    for (std::size_t i = 0; i < c.particles.size(); ++i)
        if (c.particles.type[i] == ParticleType::dummy)
        {
            EXPECT_EQ(c.particles.pressure[i], 0.0);
        }
}

TEST(WallPressureAdami2012, gradientNextToTheFloorIsRhoGWithTheDummies)
{
    Column c;
    const vectorField without = c.gradient(false);
    boundaries::WallPressureAdami2012(rho, gravity).assign(c.particles, c.list, c.weights.gradient, {});
    const vectorField with = c.gradient(true);
    int rowParticles = 0;
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        if (!c.nextToTheFloor(i)) continue;
        ++rowParticles;
        EXPECT_NEAR(with[i].y() / (-rho * g), 1.0, 1e-9);
        EXPECT_NEAR(with[i].x() / (rho * g), 0.0, 1e-9);
        // dummies left out (model none): the neighbour 2 L0 below is missing; with phihat the
        // pressure 2 L0 above (eq. 9), its term is d/n0 (4 rho g L0) (2 L0)/(2 L0)^2 w(2 L0),
        // so the gradient is 4 w(2 L0)/n0 = 3.06 % short of rho g
        const scalar deficit = 4.0 * (2.1 / 2.0 - 1.0) / c.kernel.n0Gradient();
        EXPECT_NEAR(without[i].y() / (-rho * g), 1.0 - deficit, 1e-9);
        EXPECT_NEAR(deficit, 0.0306, 1e-4);
    }
    EXPECT_EQ(rowParticles, 16);
}

TEST(WallPressureNone, dummiesKeepZeroAndStayOutOfTheGradient)
{
    Column c;
    const auto none = boundaries::selectWallPressure(io::Dictionary(), rho, gravity);
    EXPECT_EQ(none->name(), "none");
    EXPECT_FALSE(none->dummiesInGradient());
    none->assign(c.particles, c.list, c.weights.gradient, {});
    for (std::size_t i = 0; i < c.particles.size(); ++i)
        if (c.particles.type[i] == ParticleType::dummy)
        {
            EXPECT_EQ(c.particles.pressure[i], 0.0);
        }
}

TEST(WallPressureAdami2012, threeDimensionsDummiesUnderAColumnAtRestCarryRhoGDepth)
{
    // a 3-D column 0.1 x 0.1 m, 0.15 m deep, z vertical, in a tank as deep as the water; the
    // dummies within reach of a fluid or wall particle carry rho g (depth - z)
    const scalar h = 0.15;
    const Vector gravity3(0, 0, -g);
    generation::ParticleGenerator generator(L0, 3);
    generator.addFluidBox("water", Vector::Zero(), Vector(0.1, 0.1, h), Vector::Zero(), true, rho,
                          g);
    generator.addTank("tank", Vector::Zero(), Vector(0.1, 0.1, h), true, 1, 2);
    ParticleSet p = generator.build();
    auto atRest = [&](const Vector& r) { return rho * g * (h - r.z()); };
    for (std::size_t i = 0; i < p.size(); ++i)
        p.pressure[i] = p.hasPressure(i) ? atRest(p.position[i]) : 0;
    const kernel::Kernel k3(std::make_unique<kernel::KoshizukaOkaWeight>(), 2.1 * L0, 2.1 * L0,
                            2.1 * L0, L0, 3);
    NeighbourList list;
    CellList(3).build(p, k3.maxRadius(), list);
    kernel::PairWeights w;
    k3.weigh(list, w);
    boundaries::WallPressureAdami2012(rho, gravity3).assign(p, list, w.gradient, {});
    int wet = 0, unreached = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] != ParticleType::dummy) continue;
        const Vector& r = p.position[i];
        bool reached = false; // a fluid or wall particle within the gradient's radius
        for (std::size_t j = 0; j < p.size() && !reached; ++j)
            reached = p.hasPressure(j) && (p.position[j] - r).norm() < k3.reGradient();
        if (!reached)
        {
            // beyond every source's reach: the three outer sites of each vertical edge at its
            // 16 levels (192, the 2-D corners' 3 at every height) and the outer rims of the two
            // lower floor layers (60 and 112)
            ++unreached;
            EXPECT_EQ(p.pressure[i], 0.0) << r.transpose();
            continue;
        }
        ++wet;
        EXPECT_NEAR(p.pressure[i] / atRest(r), 1.0, 1e-9) << r.transpose();
    }
    EXPECT_EQ(wet + unreached, p.count(ParticleType::dummy));
    EXPECT_EQ(unreached, 364);
}

TEST(WallPressureAdami2012, threeDimensionsGradientNextToTheFloorIsRhoGWithTheDummies)
{
    // the 3-D column of the test above, fluid and wall particles at rho g (h - z): on the
    // lowest fluid layer (z = L0/2) away from the side walls the pressure gradient (eq. 9,
    // d = 3) with Adami's dummies is -rho g z-hat exactly. Without them the one neighbour
    // within re two spacings below, a dummy, is missing: with phihat the pressure 2 L0 above,
    // its term is d/n0 (4 rho g L0)(2 L0)/(2 L0)^2 w(2 L0) = 3/n0 0.1 rho g, so the gradient is
    // 0.3/n0 = 2.08 % short of rho g (2-D: 0.2/n0 = 3.06 %)
    const scalar h = 0.15, side = 0.1;
    const Vector gravity3(0, 0, -g);
    generation::ParticleGenerator generator(L0, 3);
    generator.addFluidBox("water", Vector::Zero(), Vector(side, side, h), Vector::Zero(), true,
                          rho, g);
    generator.addTank("tank", Vector::Zero(), Vector(side, side, h), true, 1, 2);
    ParticleSet p = generator.build();
    for (std::size_t i = 0; i < p.size(); ++i)
        p.pressure[i] = p.hasPressure(i) ? rho * g * (h - p.position[i].z()) : 0;
    const kernel::Kernel k3(std::make_unique<kernel::KoshizukaOkaWeight>(), 2.1 * L0, 2.1 * L0,
                            2.1 * L0, L0, 3);
    NeighbourList list;
    CellList(3).build(p, k3.maxRadius(), list);
    kernel::PairWeights w;
    k3.weigh(list, w);
    vectorField without, with;
    operators::gradient(p, list, w.gradient, p.pressure, k3.n0Gradient(), 3, without, false);
    boundaries::WallPressureAdami2012(rho, gravity3).assign(p, list, w.gradient, {});
    operators::gradient(p, list, w.gradient, p.pressure, k3.n0Gradient(), 3, with, true);
    const scalar deficit = 3 * 4.0 * 2 / 4 * (2.1 / 2.0 - 1.0) / k3.n0Gradient();
    EXPECT_NEAR(deficit, 0.0208, 1e-4);
    int layer = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const Vector& r = p.position[i];
        if (!p.isFluid(i) || r.z() > L0 || r.x() < 2 * L0 || r.x() > side - 2 * L0 ||
            r.y() < 2 * L0 || r.y() > side - 2 * L0)
            continue;
        ++layer;
        EXPECT_NEAR(with[i].z() / (-rho * g), 1.0, 1e-9) << r.transpose();
        EXPECT_NEAR(with[i].head<2>().norm() / (rho * g), 0.0, 1e-9) << r.transpose();
        EXPECT_NEAR(without[i].z() / (-rho * g), 1.0 - deficit, 1e-9) << r.transpose();
    }
    EXPECT_EQ(layer, 36);
}

TEST(WallPressureAdami2012, aMovingTanksDummiesTakeTheApparentGravityGMinusTheWallsAcceleration)
{
    // the column's tank oscillating sideways, x = A sin(omega t) with A = 0.1 m, omega = 10/s
    // (constant/motionProperties), taken at t = pi / (2 omega): at rest, accelerating at
    // a = -A omega^2 = -10 m/s^2. The fluid and wall pressure is the accelerated tank's,
    // p = p0 + rho (g - a).(r - r0), and Adami's extrapolation with g - a gives every dummy
    // within reach that field exactly (with g alone, off by rho a . (r_d - r_j))
    const fs::path root = fs::path(MPS_TEST_TMP) / "wallPressure-accelerated";
    fs::remove_all(root);
    fs::create_directories(root / "constant");
    fs::create_directories(root / "system");
    Column c;
    generation::ParticleIds tank;
    for (std::size_t i = 0; i < c.particles.size(); ++i)
        if (!c.particles.isFluid(i)) tank.note(c.particles.type[i], c.particles.id[i]);
    const io::Case caseDir(root);
    generation::writeParticleRegions(caseDir, {{"tank", "tank", tank, {}}});
    io::writeTimeDirectory(root, "0", c.particles, {}, io::WriteFormat::binary, 17);
    std::ofstream(root / "system" / "controlDict")
        << "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
           "endTime 1;\n";
    std::ofstream(root / "constant" / "motionProperties")
        << "FoamFile { version 2.0; format ascii; class dictionary; object motionProperties; }\n"
           "tank { regions (tank); solidBodyMotionFunction oscillatingLinearMotion;\n"
           "       oscillatingLinearMotionCoeffs { amplitude (0.1 0 0); omega 10; } }\n";
    motion::MovingWalls walls(caseDir, c.particles);
    const scalar t = std::numbers::pi / 20;
    walls.moveTo(c.particles, t);
    const Vector a(-10, 0, 0), apparent = Vector(0, -g, 0) - a;
    std::size_t moved = 0;
    for (std::size_t i = 0; i < c.particles.size(); ++i)
        if (!c.particles.isFluid(i))
        {
            ++moved;
            EXPECT_LT((walls.acceleration(c.particles, i) - a).norm(), 1e-12);
            EXPECT_LT(c.particles.velocity[i].norm(), 1e-14);
        }
    EXPECT_EQ(moved, c.particles.size() - c.particles.count(ParticleType::fluid));
    // the fluid moved with its tank, at the accelerated tank's pressure
    const Vector shift(0.1, 0, 0);
    auto accelerated = [&](const Vector& r) {
        return rho * g * depth + rho * apparent.dot(r - shift) + rho * 10 * width;
    };
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        if (c.particles.isFluid(i)) c.particles.position[i] += shift;
        c.particles.pressure[i] = c.particles.hasPressure(i) ? accelerated(c.particles.position[i]) : 0;
    }
    CellList(2).build(c.particles, c.kernel.maxRadius(), c.list);
    c.kernel.weigh(c.list, c.weights);
    boundaries::WallPressureAdami2012(rho, Vector(0, -g, 0))
        .assign(c.particles, c.list, c.weights.gradient, walls);
    int wet = 0;
    for (std::size_t i = 0; i < c.particles.size(); ++i)
    {
        if (c.particles.type[i] != ParticleType::dummy || c.particles.pressure[i] == 0) continue;
        ++wet;
        EXPECT_NEAR(c.particles.pressure[i] / accelerated(c.particles.position[i]), 1.0, 1e-9)
            << c.particles.position[i].transpose();
    }
    EXPECT_GT(wet, 100);
}
