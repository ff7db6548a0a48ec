// The collision model of Wu et al. 2014 (eq. 17): momentum, restitution, walls; dynamic
// stabilisation (Tsuruta et al. 2013): approach stopped exactly, momentum, range, walls. In 3-D:
// momentum of a random cloud with either model, a pair off every axis, a wall off every axis.

#include "collision/CollisionTsuruta2013.hpp"
#include "collision/CollisionWu2014.hpp"
#include "core/Error.hpp"
#include "neighbours/CellList.hpp"

#include <gtest/gtest.h>

#include <iostream>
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

/// 400 fluid particles at random in a 0.1 m square, with random velocities.
ParticleSet randomCloud(unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<scalar> u(0, 1);
    ParticleSet p;
    for (int i = 0; i < 400; ++i)
    {
        p.add(Vector(0.1 * u(random), 0.1 * u(random), 0), ParticleType::fluid, i);
        p.velocity.back() = Vector(u(random) - 0.5, u(random) - 0.5, 0);
    }
    return p;
}

/// The sum of the velocities (equal masses).
Vector momentum(const ParticleSet& p)
{
    Vector sum = Vector::Zero();
    for (const auto& v : p.velocity) sum += v;
    return sum;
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

TEST(CollisionWu2014, randomCloudConservesMomentumAndChangesEveryParticleInContact)
{
    // the particles with a partner closer than 0.99 L0 and approaching it (brute force over all
    // pairs) change velocity, no other does: measured 398 of the 400 (the cloud is dense, about
    // 0.5 L0 apart on average)
    ParticleSet p = randomCloud(5);
    const ParticleSet start = p;
    std::vector<bool> inContact(p.size(), false);
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = 0; j < p.size(); ++j)
        {
            const Vector rij = p.position[j] - p.position[i];
            if (j != i && rij.norm() < 0.99 * L0 &&
                (p.velocity[i] - p.velocity[j]).dot(rij) > 0)
                inContact[i] = true;
        }
    collide(p);
    int changed = 0, contacts = 0, wrong = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const bool moved = p.velocity[i] != start.velocity[i];
        changed += moved;
        contacts += inContact[i];
        wrong += moved != inContact[i];
    }
    std::cout << "[ numbers  ] Wu2014, random cloud of 400: " << contacts
              << " in contact, " << changed << " velocities changed" << std::endl;
    EXPECT_LT((momentum(p) - momentum(start)).norm(), 1e-12);
    EXPECT_EQ(wrong, 0) << "particles changed without contact or in contact and unchanged";
    EXPECT_GT(contacts, 300) << "the cloud has close approaching pairs";
}

namespace {
constexpr scalar alphaDS = 0.8;

void stabilise(ParticleSet& p)
{
    NeighbourList list;
    CellList(2).build(p, 2.1 * L0, list);
    collision::CollisionTsuruta2013(alphaDS, L0).collide(p, list, dt);
}
} // namespace

TEST(CollisionTsuruta2013, approachingPairStopsApproachingAndKeepsItsMomentum)
{
    ParticleSet p;
    p.add(Vector(0, 0, 0), ParticleType::fluid, 0);
    p.add(Vector(0.0042, 0.0056, 0), ParticleType::fluid, 1); // d = 0.007 < 0.8 L0
    p.velocity[0] = Vector(1.0, 0.5, 0);
    p.velocity[1] = Vector(-0.2, 0.3, 0);
    const ParticleSet before = p;
    const Vector e = (p.position[1] - p.position[0]).normalized();
    ASSERT_GT((p.velocity[0] - p.velocity[1]).dot(e), 0);
    stabilise(p);
    EXPECT_NEAR((p.velocity[0] - p.velocity[1]).dot(e), 0, 1e-15);
    EXPECT_NEAR((p.velocity[0] + p.velocity[1] - before.velocity[0] - before.velocity[1]).norm(),
                0, 1e-15);
    for (int i : {0, 1})
    {
        const Vector dv = p.velocity[i] - before.velocity[i];
        EXPECT_NEAR((dv - dv.dot(e) * e).norm(), 0, 1e-15) << "along the line of centres only";
        EXPECT_NEAR((p.position[i] - before.position[i] - dt * dv).norm(), 0, 1e-18);
    }
}

TEST(CollisionTsuruta2013, separatingOrDistantPairsAreUntouched)
{
    ParticleSet p;
    p.add(Vector(0, 0, 0), ParticleType::fluid, 0);
    p.add(Vector(0.007, 0, 0), ParticleType::fluid, 1);  // close but separating
    p.add(Vector(0.5, 0, 0), ParticleType::fluid, 2);
    p.add(Vector(0.5081, 0, 0), ParticleType::fluid, 3); // approaching at 0.81 L0: beyond 0.8 L0
    p.velocity[0] = Vector(-1, 0, 0);
    p.velocity[1] = Vector(1, 0, 0);
    p.velocity[2] = Vector(1, 0, 0);
    p.velocity[3] = Vector(-1, 0, 0);
    const ParticleSet before = p;
    stabilise(p);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(p.velocity[i], before.velocity[i]);
        EXPECT_EQ(p.position[i], before.position[i]);
    }
}

TEST(CollisionTsuruta2013, aFluidParticleStopsAtAWallThatDoesNotMove)
{
    ParticleSet p;
    p.add(Vector(0, 0.005, 0), ParticleType::fluid, 0);
    p.add(Vector(0, -0.002, 0), ParticleType::wall, 1);
    p.add(Vector(0.004, -0.002, 0), ParticleType::dummy, 2);
    p.velocity[0] = Vector(0.3, -2.0, 0);
    stabilise(p);
    EXPECT_EQ(p.velocity[1], Vector::Zero());
    EXPECT_EQ(p.position[1], Vector(0, -0.002, 0));
    EXPECT_EQ(p.position[2], Vector(0.004, -0.002, 0));
    // the wall below is 0.7 L0 away, the dummy 0.81 L0: only the wall acts
    EXPECT_NEAR(p.velocity[0].y(), 0.0, 1e-15);
    EXPECT_NEAR(p.velocity[0].x(), 0.3, 1e-15);
}

TEST(CollisionTsuruta2013, randomCloudConservesMomentumToRoundOff)
{
    ParticleSet p = randomCloud(7);
    const ParticleSet start = p;
    stabilise(p);
    int changed = 0;
    for (std::size_t i = 0; i < p.size(); ++i) changed += p.velocity[i] != start.velocity[i];
    EXPECT_LT((momentum(p) - momentum(start)).norm(), 1e-12);
    EXPECT_GT(changed, 50) << "the cloud has close approaching pairs";
}

TEST(CollisionTsuruta2013, alphaDSOutsideZeroToOneIsAnError)
{
    const io::Dictionary dict =
        io::Dictionary::parse("model Tsuruta2013;\nTsuruta2013Coeffs { alphaDS 1.5; }\n",
                              "collision", "system/mpsSolution/collision");
    try
    {
        collision::selectCollision(dict, L0);
        FAIL() << "no error for alphaDS 1.5";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.message(), "alphaDS must lie in (0, 1] (it is in units of L0)");
        EXPECT_EQ(e.line(), 2);
    }
}

namespace {

/// 2000 fluid particles at random in a 0.1 m cube (about 0.8 L0 apart) above a floor of wall
/// particles, random velocities; the 3-D neighbour list within 2.1 L0.
ParticleSet randomCloud3(unsigned seed, NeighbourList& list)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<scalar> u(0, 1);
    ParticleSet p;
    for (int i = 0; i < 2000; ++i)
    {
        p.add(Vector(0.1 * u(random), 0.1 * u(random), 0.1 * u(random)), ParticleType::fluid, i);
        p.velocity.back() = Vector(u(random) - 0.5, u(random) - 0.5, u(random) - 0.5);
    }
    CellList(3).build(p, 2.1 * L0, list);
    return p;
}

} // namespace

TEST(Collisions3D, randomCloudConservesMomentumWithEitherModel)
{
    for (const bool tsuruta : {false, true})
    {
        NeighbourList list;
        ParticleSet p = randomCloud3(11, list);
        const ParticleSet start = p;
        if (tsuruta)
            collision::CollisionTsuruta2013(alphaDS, L0).collide(p, list, dt);
        else
            collision::CollisionWu2014(0.2, 0.99, L0).collide(p, list, dt);
        int changed = 0;
        for (std::size_t i = 0; i < p.size(); ++i) changed += p.velocity[i] != start.velocity[i];
        const Vector drift = momentum(p) - momentum(start);
        EXPECT_LT(drift.norm(), 1e-12) << (tsuruta ? "Tsuruta2013" : "Wu2014");
        EXPECT_GT(changed, 100) << "the cloud has close approaching pairs";
    }
}

TEST(Collisions3D, anApproachingPairOutOfPlaneReversesAlongItsLineOfCentres)
{
    ParticleSet p;
    p.add(Vector(0, 0, 0), ParticleType::fluid, 0);
    p.add(Vector(0.002, 0.004, 0.008), ParticleType::fluid, 1); // d = 0.00917 < 0.99 L0
    p.velocity[0] = Vector(0.3, 0.5, 1.0);
    p.velocity[1] = Vector(-0.2, 0.3, -0.4);
    const Vector n = (p.position[1] - p.position[0]).normalized();
    const Vector before = p.velocity[0] + p.velocity[1];
    const scalar approach = (p.velocity[0] - p.velocity[1]).dot(n);
    ASSERT_GT(approach, 0);
    NeighbourList list;
    CellList(3).build(p, 2.1 * L0, list);
    collision::CollisionWu2014(0.2, 0.99, L0).collide(p, list, dt);
    EXPECT_NEAR((p.velocity[0] - p.velocity[1]).dot(n), -0.2 * approach, 1e-14);
    EXPECT_NEAR((p.velocity[0] + p.velocity[1] - before).norm(), 0, 1e-15);
}

TEST(Collisions3D, atAWallOnlyTheNormalVelocityChangesWithEitherModel)
{
    // a fluid particle 0.7 L0 from a wall particle along an off-axis line of centres n (wall to
    // fluid), approaching it: Wu2014 reverses the normal velocity with restitution 0.2,
    //   v' = v - (1 + 0.2)(v.n) n,
    // Tsuruta2013 removes it, v' = v - (v.n) n; the tangential part (both components) is kept,
    // the wall does not move, and r* moves by dt (v' - v)
    const Vector n = Vector(0.3, -0.5, 0.81).normalized();
    const Vector wall(0.05, 0.05, 0.05), v(0.3, 0.2, -1.5);
    ASSERT_LT(v.dot(n), 0) << "approaching";
    for (const bool tsuruta : {false, true})
    {
        ParticleSet p;
        p.add(wall, ParticleType::wall, 0);
        p.add(wall + 0.7 * L0 * n, ParticleType::fluid, 1);
        p.velocity[1] = v;
        NeighbourList list;
        CellList(3).build(p, 2.1 * L0, list);
        if (tsuruta)
            collision::CollisionTsuruta2013(alphaDS, L0).collide(p, list, dt);
        else
            collision::CollisionWu2014(0.2, 0.99, L0).collide(p, list, dt);
        const Vector expected = v - (tsuruta ? 1.0 : 1.2) * v.dot(n) * n;
        const char* model = tsuruta ? "Tsuruta2013" : "Wu2014";
        EXPECT_NEAR((p.velocity[1] - expected).norm(), 0, 1e-14) << model;
        EXPECT_NEAR((p.velocity[1] - p.velocity[1].dot(n) * n - (v - v.dot(n) * n)).norm(), 0,
                    1e-14)
            << model << ": tangential part";
        EXPECT_NEAR((p.position[1] - (wall + 0.7 * L0 * n + dt * (expected - v))).norm(), 0,
                    1e-15)
            << model;
        EXPECT_EQ(p.velocity[0], Vector::Zero()) << model;
        EXPECT_EQ(p.position[0], wall) << model;
    }
}
