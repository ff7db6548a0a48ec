// Function-object definitions: probe averaging and the surge-front position.

#include "../TestLattice.hpp"
#include "functionObjects/Probes.hpp"
#include "functionObjects/SurgeFront.hpp"

#include <gtest/gtest.h>

using namespace mps;

TEST(Probes, weightedMeanOfFluidAndWallParticlesOnly)
{
    ParticleSet p;
    p.add(Vector(0, 0, 0), ParticleType::fluid, 0);
    p.add(Vector(0.01, 0, 0), ParticleType::wall, 1);
    p.add(Vector(0.005, 0, 0), ParticleType::dummy, 2);
    p.add(Vector(0.5, 0, 0), ParticleType::fluid, 3);
    p.pressure = {100, 300, 1e6, 1e6};
    // at x = 0.0025 with R = 0.01: weights 0.75 (fluid) and 0.25 (wall)
    const auto [pressure, velocity] = functionObjects::Probes::sample(p, Vector(0.0025, 0, 0), 0.01);
    EXPECT_NEAR(pressure, (0.75 * 100 + 0.25 * 300) / 1.0, 1e-9);
    EXPECT_EQ(velocity, Vector::Zero());
    EXPECT_EQ(functionObjects::Probes::sample(p, Vector(2, 2, 0), 0.01).first, 0.0); // dry
}

TEST(SurgeFront, largestXNearTheFloorIgnoringSprayAndHighParticles)
{
    ParticleSet p = test::lattice(10, 5, 0.01); // x up to 0.09, y up to 0.04
    std::fill(p.numberDensity.begin(), p.numberDensity.end(), 6.0);
    p.add(Vector(0.30, 0.005, 0), ParticleType::fluid, 50); // spray: low number density
    p.numberDensity.back() = 1.0;
    p.add(Vector(0.20, 0.5, 0), ParticleType::fluid, 51);   // high above the floor
    p.numberDensity.back() = 6.0;
    EXPECT_DOUBLE_EQ(functionObjects::SurgeFront::front(p, 0.0, 0.02, 3.0), 0.09);
}
