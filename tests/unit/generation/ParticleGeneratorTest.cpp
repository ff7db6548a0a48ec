// createParticles' regions: counts of fluid, wall and dummy particles for small tanks.

#include "core/Error.hpp"
#include "io/Dictionary.hpp"
#include "generation/ParticleGenerator.hpp"
#include "generation/Region.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

using namespace mps;

namespace {
ParticleSet generate(const std::string& text, scalar L0 = 0.1, int dimension = 2)
{
    const io::Dictionary d = io::Dictionary::parse(text, "system/createParticlesDict",
                                                   "system/createParticlesDict");
    std::ostringstream log;
    const Vector g = dimension == 2 ? Vector(0, -9.81, 0) : Vector(0, 0, -9.81);
    return generation::generateParticles(d, L0, dimension, 1000, g, log);
}
} // namespace

TEST(ParticleGenerator, closedTankWithOneWallAndTwoDummyLayers)
{
    // 4 x 3 interior; layers around it: 1 wall ring, 2 dummy rings
    const ParticleSet p = generate(R"(regions {
        water { type fluidBox; min (0 0 0); max (0.4 0.2 0); }
        tank  { type tank; min (0 0 0); max (0.4 0.3 0); }
    })");
    EXPECT_EQ(p.count(ParticleType::fluid), 8);
    EXPECT_EQ(p.count(ParticleType::wall), 6 * 5 - 4 * 3);  // 18
    EXPECT_EQ(p.count(ParticleType::dummy), 10 * 9 - 6 * 5); // 60
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(p.id[i], static_cast<label>(i));
    }
}

TEST(ParticleGenerator, openTopLeavesOutTheLid)
{
    const ParticleSet p = generate(R"(regions {
        tank  { type tank; min (0 0 0); max (0.4 0.3 0); openTop yes; }
        water { type fluidBox; min (0 0 0); max (0.4 0.1 0); }
    })");
    EXPECT_EQ(p.count(ParticleType::wall), 6 * 4 - 4 * 3);  // 12: floor row of 6, sides of 3
    EXPECT_EQ(p.count(ParticleType::dummy), 10 * 6 - 6 * 4); // 36
}

TEST(ParticleGenerator, fluidInsideASolidIsRemovedAndHydrostaticPressureSet)
{
    const ParticleSet p = generate(R"(regions {
        water    { type fluidBox; min (0 0 0); max (0.4 0.3 0); hydrostaticPressure yes; }
        obstacle { type solidBox; min (0.1 0 0); max (0.4 0.2 0); wallLayers 1; }
    })");
    // obstacle 3 x 2 sites, all within one layer of its surface: all wall
    EXPECT_EQ(p.count(ParticleType::wall), 6);
    EXPECT_EQ(p.count(ParticleType::fluid), 12 - 6);
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.isFluid(i))
        {
            EXPECT_NEAR(p.pressure[i], 1000 * 9.81 * (0.3 - p.position[i].y()), 1e-9);
        }
}

TEST(ParticleGenerator, emptyRegionIsAnError)
{
    try
    {
        generate("regions {\n water { type fluidBox; min (0 0 0);\n max (0.4 0 0); }\n}\n");
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.message(), "region water is empty: max must exceed min in every direction");
        EXPECT_EQ(e.line(), 3);
    }
}

TEST(ParticleGenerator, regionTypesAreSelectedByWordAndAnUnknownOneListsThem)
{
    // what createParticles -listModels prints
    EXPECT_EQ(generation::regionTypes().names(),
              (std::vector<word>{"cylinder", "fluidBox", "polygon", "solidBox", "sphere",
                                 "surfaceFluid", "surfaceSolid", "surfaceWall", "tank"}));
    try
    {
        generate("regions {\n water { type cone;\n min (0 0 0); max (0.4 0.2 0); }\n}\n");
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.message(), "Unknown type 'cone' in dictionary "
                               "\"system/createParticlesDict/regions/water\"\n\n"
                               "Valid type words are :\n9\n(\n    cylinder\n    fluidBox\n"
                               "    polygon\n    solidBox\n    sphere\n    surfaceFluid\n"
                               "    surfaceSolid\n    surfaceWall\n    tank\n)\n");
        EXPECT_EQ(e.line(), 2);
    }
}

// 3-D: z is vertical (core/Vertical.hpp)
TEST(ParticleGenerator3D, closedTankIsAShellOfWallAndDummyLayers)
{
    // 4 x 3 x 2 interior; around it 1 wall shell, 2 dummy shells
    const ParticleSet p = generate(R"(regions {
        water { type fluidBox; min (0 0 0); max (0.4 0.3 0.1); }
        tank  { type tank; min (0 0 0); max (0.4 0.3 0.2); }
    })", 0.1, 3);
    EXPECT_EQ(p.count(ParticleType::fluid), 4 * 3 * 1);
    EXPECT_EQ(p.count(ParticleType::wall), 6 * 5 * 4 - 4 * 3 * 2);  // 96
    EXPECT_EQ(p.count(ParticleType::dummy), 10 * 9 * 8 - 6 * 5 * 4); // 600
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(p.id[i], static_cast<label>(i));
        if (p.type[i] == ParticleType::wall)
        {
            // every wall particle lies just outside the interior, in one of the three directions
            const Vector& r = p.position[i];
            const bool outside = r.x() < 0 || r.x() > 0.4 || r.y() < 0 || r.y() > 0.3 ||
                                 r.z() < 0 || r.z() > 0.2;
            const bool near = r.x() > -0.1 && r.x() < 0.5 && r.y() > -0.1 && r.y() < 0.4 &&
                              r.z() > -0.1 && r.z() < 0.3;
            EXPECT_TRUE(outside && near) << i;
        }
    }
}

TEST(ParticleGenerator3D, openTopLeavesOutTheLidAlongZ)
{
    const ParticleSet p = generate(R"(regions {
        tank  { type tank; min (0 0 0); max (0.4 0.3 0.2); openTop yes; }
        water { type fluidBox; min (0 0 0); max (0.4 0.3 0.1); }
    })", 0.1, 3);
    // a closed shell less its lid: the sites with z above the interior are left out
    EXPECT_EQ(p.count(ParticleType::wall), 6 * 5 * 3 - 4 * 3 * 2);  // 66
    EXPECT_EQ(p.count(ParticleType::dummy), 10 * 9 * 5 - 6 * 5 * 3); // 360
    scalar top = -1;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!p.isFluid(i)) top = std::max(top, p.position[i].z());
    EXPECT_NEAR(top, 0.15, 1e-12); // the highest boundary site is inside the interior's height
}

TEST(ParticleGenerator3D, solidBoxIsWallOutsideDummyInsideAndHydrostaticAlongZ)
{
    const ParticleSet p = generate(R"(regions {
        water { type fluidBox; min (0 0 0); max (0.8 0.6 0.5); hydrostaticPressure yes; }
        box   { type solidBox; min (0.2 0.1 0); max (0.6 0.5 0.4); wallLayers 1; }
    })", 0.1, 3);
    // box 4 x 4 x 4 sites: the 2 x 2 x 2 inside are dummy, the 56 others wall; the fluid
    // sites inside the box are removed
    EXPECT_EQ(p.count(ParticleType::wall), 64 - 8);
    EXPECT_EQ(p.count(ParticleType::dummy), 8);
    EXPECT_EQ(p.count(ParticleType::fluid), 8 * 6 * 5 - 64);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const Vector& r = p.position[i];
        if (p.isFluid(i))
        {
            EXPECT_NEAR(p.pressure[i], 1000 * 9.81 * (0.5 - r.z()), 1e-9);
        }
        if (p.type[i] == ParticleType::dummy)
        {
            EXPECT_TRUE(r.x() > 0.3 && r.x() < 0.5 && r.y() > 0.2 && r.y() < 0.4 &&
                        r.z() > 0.1 && r.z() < 0.3)
                << "dummy particles only inside the box's wall layer";
        }
    }
}
