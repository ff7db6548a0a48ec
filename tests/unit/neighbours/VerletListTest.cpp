// The Verlet list: after moves below half its skin its filtered candidates are the cell list's
// neighbours at the new positions (the same pairs, the same distances to the bit), without a
// search; a move beyond half the skin, a reordering or a search asked for searches again.

#include "neighbours/VerletList.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

using namespace mps;

namespace {

/// Every (i, j, distance) of a list, sorted: the list up to its order.
std::set<std::tuple<std::size_t, int, scalar>> pairsOf(const NeighbourList& list, std::size_t n)
{
    std::set<std::tuple<std::size_t, int, scalar>> pairs;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = list.begin(i); k < list.end(i); ++k)
            pairs.emplace(i, list.index[k], list.distance[k]);
    return pairs;
}

ParticleSet randomParticles(std::mt19937& random, int count)
{
    std::uniform_real_distribution<scalar> u(0, 1);
    ParticleSet p;
    for (int i = 0; i < count; ++i)
    {
        const ParticleType t = i % 7 == 0    ? ParticleType::wall
                               : i % 11 == 0 ? ParticleType::dummy
                               : i % 13 == 0 ? ParticleType::inactive
                                             : ParticleType::fluid;
        p.add(Vector(u(random), 0.5 * u(random), 0), t, i);
    }
    return p;
}

} // namespace

TEST(VerletList, filteredCandidatesAreTheCellListsNeighboursAfterSmallMoves)
{
    std::mt19937 random(7);
    ParticleSet p = randomParticles(random, 2000);
    const scalar radius = 0.037, skin = 0.01;
    VerletList verlet(2, skin);
    CellList cells(2);
    NeighbourList list, expected;
    verlet.build(p, radius, list, true);
    cells.build(p, radius, expected);
    EXPECT_EQ(pairsOf(list, p.size()), pairsOf(expected, p.size()));
    // five moves of every particle by up to 0.9 skin/2 in all from the search
    std::uniform_real_distribution<scalar> step(-0.09 * skin / std::sqrt(2.0),
                                                0.09 * skin / std::sqrt(2.0));
    for (int move = 0; move < 5; ++move)
    {
        for (auto& r : p.position) r += Vector(step(random), step(random), 0);
        verlet.build(p, radius, list, false);
        cells.build(p, radius, expected);
        ASSERT_EQ(pairsOf(list, p.size()), pairsOf(expected, p.size())) << "move " << move;
    }
    EXPECT_EQ(verlet.searches(), 1);
    EXPECT_EQ(verlet.filters(), 5);

    // one particle beyond half the skin: a search
    std::size_t fluid = 0;
    while (!p.isFluid(fluid)) ++fluid;
    p.position[fluid] += Vector(0.6 * skin, 0, 0);
    verlet.build(p, radius, list, false);
    cells.build(p, radius, expected);
    EXPECT_EQ(pairsOf(list, p.size()), pairsOf(expected, p.size()));
    EXPECT_EQ(verlet.searches(), 2);
    // the particles in another order (the same ids elsewhere): a search
    std::vector<int> order(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) order[i] = static_cast<int>(p.size() - 1 - i);
    ParticleSet scratch;
    p.permute(order, scratch);
    verlet.build(p, radius, list, false);
    EXPECT_EQ(verlet.searches(), 3);
    // asked for
    verlet.build(p, radius, list, true);
    EXPECT_EQ(verlet.searches(), 4);
    EXPECT_EQ(verlet.filters(), 5);
}

// A particle deactivated after the search leaves every filtered list and has none of its own.
TEST(VerletList, aParticleDeactivatedSinceTheSearchIsNobodysNeighbour)
{
    std::mt19937 random(11);
    ParticleSet p = randomParticles(random, 500);
    VerletList verlet(2, 0.01);
    NeighbourList list, expected;
    verlet.build(p, 0.05, list, true);
    std::size_t fluid = 0;
    while (!p.isFluid(fluid)) ++fluid;
    p.type[fluid] = ParticleType::inactive;
    verlet.build(p, 0.05, list, false);
    CellList(2).build(p, 0.05, expected);
    EXPECT_EQ(pairsOf(list, p.size()), pairsOf(expected, p.size()));
    EXPECT_EQ(list.begin(fluid), list.end(fluid));
    EXPECT_EQ(verlet.filters(), 1);
}

// Without a skin every call is the cell list's search, in its order.
TEST(VerletList, withoutASkinEveryCallIsTheCellListsSearch)
{
    std::mt19937 random(3);
    ParticleSet p = randomParticles(random, 500);
    VerletList verlet(2, 0);
    NeighbourList list, expected;
    for (int call = 0; call < 2; ++call)
    {
        verlet.build(p, 0.05, list, false);
        CellList(2).build(p, 0.05, expected);
        EXPECT_EQ(list.offset, expected.offset);
        EXPECT_EQ(list.index, expected.index);
        EXPECT_EQ(list.distance, expected.distance);
    }
    EXPECT_EQ(verlet.searches(), 2);
    EXPECT_EQ(verlet.filters(), 0);
}
