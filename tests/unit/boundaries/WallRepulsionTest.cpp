// Wall repulsion (eq. 16 after Monaghan 1994): its force against the formula, its range, which
// particles it acts between, and the none model; in 3-D along the line of centres, over the
// floor of a generated tank and in its corner.

#include "boundaries/WallRepulsionMonaghan1994.hpp"
#include "generation/ParticleGenerator.hpp"
#include "neighbours/CellList.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace mps;

namespace {

constexpr scalar L0 = 0.01;

/// A fluid particle at height y above a wall particle at the origin, and the repulsion on it.
Vector accelerationAt(scalar y, const boundaries::WallRepulsion& model,
                      ParticleType partner = ParticleType::wall)
{
    ParticleSet p;
    p.add(Vector(0, 0, 0), partner, 0);
    p.add(Vector(0, y, 0), ParticleType::fluid, 1);
    NeighbourList list;
    CellList(2).build(p, 2.1 * L0, list);
    vectorField a(p.size(), Vector::Zero());
    model.addTo(p, list, a);
    EXPECT_EQ(a[0], Vector::Zero()) << "a wall particle is never pushed";
    return a[1];
}

} // namespace

TEST(WallRepulsionMonaghan1994, forceInsideR0IsTheFormula)
{
    const scalar D = 5 * 9.81 * 0.6, r0 = L0;
    const boundaries::WallRepulsionMonaghan1994 model(D, r0);
    for (const scalar r : {0.5 * L0, 0.8 * L0, 0.95 * L0})
    {
        const scalar q = r0 / r;
        const scalar expected = D * (std::pow(q, 4) - std::pow(q, 2)) / (r * r) * r;
        const Vector a = accelerationAt(r, model);
        EXPECT_NEAR(a.y(), expected, 1e-9 * expected) << "r = " << r / L0 << " L0";
        EXPECT_GT(a.y(), 0) << "pushes away from the wall";
        EXPECT_EQ(a.x(), 0);
    }
}

TEST(WallRepulsionMonaghan1994, nothingAtOrBeyondR0NorFromDummies)
{
    const boundaries::WallRepulsionMonaghan1994 model(30, L0);
    EXPECT_EQ(accelerationAt(L0, model), Vector::Zero());
    EXPECT_EQ(accelerationAt(1.5 * L0, model), Vector::Zero());
    EXPECT_EQ(accelerationAt(0.5 * L0, model, ParticleType::dummy), Vector::Zero());
    EXPECT_EQ(accelerationAt(0.5 * L0, model, ParticleType::fluid), Vector::Zero());
}

TEST(WallRepulsionMonaghan1994, coefficientsFromTheDictionary)
{
    // D = 5 g H; r0 in units of L0
    const io::Dictionary dict = io::Dictionary::parse(
        "model Monaghan1994; Monaghan1994Coeffs { H 0.6; r0 0.8; }", "wallRepulsion",
        "wallRepulsion");
    const boundaries::WallRepulsionMonaghan1994 model(dict, 9.81, L0);
    EXPECT_DOUBLE_EQ(model.D(), 5 * 9.81 * 0.6);
    EXPECT_DOUBLE_EQ(model.r0(), 0.8 * L0);
    EXPECT_EQ(accelerationAt(0.85 * L0, model), Vector::Zero());
    EXPECT_GT(accelerationAt(0.75 * L0, model).y(), 0);
}

TEST(WallRepulsionMonaghan1994, threeDimensionsPushesAlongTheLineOfCentres)
{
    // a fluid particle off every axis from a wall particle, 0.8 L0 away: the formula's
    // magnitude, along r_ij
    const scalar D = 5 * 9.81 * 0.55, r0 = L0, r = 0.8 * L0;
    const boundaries::WallRepulsionMonaghan1994 model(D, r0);
    const Vector e = Vector(0.3, -0.5, 0.81).normalized();
    ParticleSet p;
    p.add(Vector(0.1, 0.1, 0.1), ParticleType::wall, 0);
    p.add(Vector(0.1, 0.1, 0.1) + r * e, ParticleType::fluid, 1);
    NeighbourList list;
    CellList(3).build(p, 2.1 * L0, list);
    vectorField a(p.size(), Vector::Zero());
    model.addTo(p, list, a);
    const scalar q = r0 / r;
    const scalar expected = D * (std::pow(q, 4) - std::pow(q, 2)) / r;
    EXPECT_EQ(a[0], Vector::Zero());
    EXPECT_NEAR((a[1] - expected * e).norm(), 0, 1e-9 * expected);
}

namespace {

/// The repulsion on one fluid particle at r in an empty 3-D tank (min at the origin, 0.1 m
/// on a side, open top; one wall layer at -L0/2 from each face, two dummy layers behind it).
Vector accelerationInA3DTank(const Vector& r, const boundaries::WallRepulsion& model)
{
    generation::ParticleGenerator generator(L0, 3);
    generator.addTank("tank", Vector::Zero(), Vector(0.1, 0.1, 0.1), true, 1, 2);
    ParticleSet p = generator.build();
    p.add(r, ParticleType::fluid, static_cast<label>(p.size()));
    NeighbourList list;
    CellList(3).build(p, 2.1 * L0, list);
    vectorField a(p.size(), Vector::Zero());
    model.addTo(p, list, a);
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
        EXPECT_EQ(a[i], Vector::Zero()) << "wall and dummy particles are never pushed";
    return a.back();
}

} // namespace

TEST(WallRepulsionMonaghan1994, threeDimensionsOverTheFloorOfATankTheSumOfItsWallParticlesInR0)
{
    // 0.5 L0 above the floor's wall layer, offset (0.3, 0.2) L0 from the wall site s0 =
    // (0.045, 0.045, -0.005): three wall particles lie within r0 = L0, at s0 + (0, 0), (L0, 0)
    // and (0, L0) (offsets from them (0.3, 0.2, 0.5), (-0.7, 0.2, 0.5), (0.3, -0.8, 0.5) L0:
    // 0.62, 0.88 and 0.99 L0); the next, (L0, L0), is at 1.17 L0 and the dummies below do
    // not push. a = sum D ((r0/r)^4 - (r0/r)^2)/r^2 (r_i - r_j)
    const scalar D = 5 * 9.81 * 0.55, r0 = L0;
    const boundaries::WallRepulsionMonaghan1994 model(D, r0);
    const Vector s0(0.045, 0.045, -0.005);
    const Vector offset(0.3 * L0, 0.2 * L0, 0.5 * L0);
    Vector expected = Vector::Zero();
    for (const Vector& site : {s0, Vector(s0 + Vector(L0, 0, 0)), Vector(s0 + Vector(0, L0, 0))})
    {
        const Vector rij = s0 + offset - site;
        const scalar q = r0 / rij.norm();
        ASSERT_GT(q, 1.0);
        expected += D * (std::pow(q, 4) - std::pow(q, 2)) / rij.squaredNorm() * rij;
    }
    const Vector a = accelerationInA3DTank(s0 + offset, model);
    EXPECT_NEAR((a - expected).norm(), 0, 1e-9 * expected.norm());
    // away from the floor, and the nearest particle's push dominates: 3.3 degrees off its
    // line of centres (the two others push 17 and 330 times less, at 82 and 73 degrees to it)
    EXPECT_GT(a.z(), 0);
    EXPECT_GT(a.normalized().dot(offset.normalized()), std::cos(5 * std::numbers::pi / 180));
}

TEST(WallRepulsionMonaghan1994, threeDimensionsInACornerAlongTheDiagonal)
{
    // 0.2 L0 from each of the three inner faces of the tank's bottom corner (0.7 L0 from each
    // wall layer): the three wall sites nearest on the faces, (-0.5, 0.5, 0.5) L0 and its
    // permutations, are at sqrt(0.67) = 0.82 L0; the edge and corner sites at 1.03 and 1.21 L0
    // are beyond r0. Their offsets (0.7, -0.3, -0.3) L0 and permutations sum to (0.1, 0.1, 0.1)
    // L0: a push along the diagonal, out of the corner
    const scalar D = 5 * 9.81 * 0.55, r0 = L0;
    const boundaries::WallRepulsionMonaghan1994 model(D, r0);
    const Vector a = accelerationInA3DTank(Vector(0.2, 0.2, 0.2) * L0, model);
    const scalar r = std::sqrt(0.67) * L0, q = r0 / r;
    const Vector expected =
        D * (std::pow(q, 4) - std::pow(q, 2)) / (r * r) * Vector(0.1, 0.1, 0.1) * L0;
    EXPECT_NEAR((a - expected).norm(), 0, 1e-9 * expected.norm());
    EXPECT_NEAR(a.normalized().dot(Vector(1, 1, 1).normalized()), 1.0, 1e-12);
}

TEST(NoWallRepulsion, addsNothing)
{
    const boundaries::NoWallRepulsion none(io::Dictionary(), 9.81, L0);
    EXPECT_EQ(accelerationAt(0.5 * L0, none), Vector::Zero());
}
