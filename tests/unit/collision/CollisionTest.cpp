// The collision model of Wu et al. 2014 (eq. 17): momentum, restitution, walls.

#include "collision/CollisionWu2014.hpp"
#include "neighbours/CellList.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace mps;

namespace {
constexpr scalar L0 = 0.01, dt = 1e-3;

void collide(ParticleSet& p, scalar alpha = 0.2)
{
    NeighbourList list;
    CellList(2).build(p, 2.1 * L0, list);
    collision::CollisionWu2014(alpha, 0.99, L0).collide(p, list, dt);
}
} // namespace

TEST(CollisionWu2014, approachingPairReversesWithRestitution)
{
    ParticleSet p;
    p.add(Vector(0, 0, 0), ParticleType::fluid, 0);
    p.add(Vector(0.0054, 0.0072, 0), ParticleType::fluid, 1); // d = 0.009 < 0.99 L0
    p.velocity[0] = Vector(1.0, 0.5, 0);
    p.velocity[1] = Vector(-0.2, 0.3, 0);
    const Vector n = (p.position[1] - p.position[0]).normalized();
    const Vector momentum = p.velocity[0] + p.velocity[1];
    const scalar before = (p.velocity[0] - p.velocity[1]).dot(n);
    const Vector tangentBefore0 = p.velocity[0] - p.velocity[0].dot(n) * n;
    ASSERT_GT(before, 0);
    collide(p);
    const scalar after = (p.velocity[0] - p.velocity[1]).dot(n);
    EXPECT_NEAR(after, -0.2 * before, 1e-14);
    EXPECT_NEAR((p.velocity[0] + p.velocity[1] - momentum).norm(), 0, 1e-15);
    EXPECT_NEAR((p.velocity[0] - p.velocity[0].dot(n) * n - tangentBefore0).norm(), 0, 1e-15);
}

TEST(CollisionWu2014, separatingOrDistantPairsAreUnchanged)
{
    ParticleSet p;
    p.add(Vector(0, 0, 0), ParticleType::fluid, 0);
    p.add(Vector(0.009, 0, 0), ParticleType::fluid, 1);  // close but separating
    p.add(Vector(0.5, 0, 0), ParticleType::fluid, 2);
    p.add(Vector(0.511, 0, 0), ParticleType::fluid, 3);  // approaching but beyond 0.99 L0
    p.velocity[0] = Vector(-1, 0, 0);
    p.velocity[1] = Vector(1, 0, 0);
    p.velocity[2] = Vector(1, 0, 0);
    p.velocity[3] = Vector(-1, 0, 0);
    const ParticleSet before = p;
    collide(p);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(p.velocity[i], before.velocity[i]);
    }
}

TEST(CollisionWu2014, wallsNeverMoveAndReflectWithRestitution)
{
    ParticleSet p;
    p.add(Vector(0, 0.005, 0), ParticleType::fluid, 0);
    p.add(Vector(0, -0.003, 0), ParticleType::wall, 1);
    p.velocity[0] = Vector(0.3, -2.0, 0);
    collide(p);
    EXPECT_EQ(p.velocity[1], Vector::Zero());
    EXPECT_EQ(p.position[1], Vector(0, -0.003, 0));
    EXPECT_NEAR(p.velocity[0].y(), 0.4, 1e-14);
    EXPECT_NEAR(p.velocity[0].x(), 0.3, 1e-14);
}

TEST(CollisionWu2014, randomCloudConservesMomentum)
{
    std::mt19937 random(5);
    std::uniform_real_distribution<scalar> u(0, 1);
    ParticleSet p;
    for (int i = 0; i < 400; ++i)
    {
        p.add(Vector(0.1 * u(random), 0.1 * u(random), 0), ParticleType::fluid, i);
        p.velocity.back() = Vector(u(random) - 0.5, u(random) - 0.5, 0);
    }
    Vector before = Vector::Zero();
    for (const auto& v : p.velocity) before += v;
    collide(p);
    Vector after = Vector::Zero();
    for (const auto& v : p.velocity) after += v;
    EXPECT_LT((after - before).norm(), 1e-12);
}
