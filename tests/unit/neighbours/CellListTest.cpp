// Cell-list neighbours equal brute force on random points.

#include "neighbours/CellList.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace mps;

TEST(CellList, equalsBruteForceOnRandomPoints)
{
    std::mt19937 random(42);
    std::uniform_real_distribution<scalar> u(0, 1);
    ParticleSet p;
    for (int i = 0; i < 2000; ++i)
    {
        const ParticleType t = i % 7 == 0 ? ParticleType::wall
                               : i % 11 == 0 ? ParticleType::dummy
                               : i % 13 == 0 ? ParticleType::inactive
                                             : ParticleType::fluid;
        p.add(Vector(u(random), 0.5 * u(random), 0), t, i);
    }
    const scalar radius = 0.037;
    CellList cells(2);
    NeighbourList list;
    cells.build(p, radius, list);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        std::vector<int> expected;
        if (p.hasPressure(i))
            for (std::size_t j = 0; j < p.size(); ++j)
                if (j != i && p.type[j] != ParticleType::inactive &&
                    (p.position[j] - p.position[i]).norm() < radius)
                    expected.push_back(static_cast<int>(j));
        std::vector<int> found(list.index.begin() + list.begin(i), list.index.begin() + list.end(i));
        std::sort(found.begin(), found.end());
        ASSERT_EQ(found, expected) << "particle " << i;
        for (std::size_t k = list.begin(i); k < list.end(i); ++k)
            EXPECT_NEAR(list.distance[k], (p.position[list.index[k]] - p.position[i]).norm(), 1e-15);
    }
}

TEST(CellList, threeDimensions)
{
    std::mt19937 random(7);
    std::uniform_real_distribution<scalar> u(0, 1);
    ParticleSet p;
    for (int i = 0; i < 800; ++i) p.add(Vector(u(random), u(random), u(random)), ParticleType::fluid, i);
    CellList cells(3);
    NeighbourList list;
    cells.build(p, 0.15, list);
    std::size_t brute = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = 0; j < p.size(); ++j)
            brute += j != i && (p.position[j] - p.position[i]).norm() < 0.15;
    EXPECT_EQ(list.pairs(), brute);
}
