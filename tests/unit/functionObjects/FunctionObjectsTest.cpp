// Function-object definitions: probe averaging and the surge-front position (both also in
// 3-D), water heights, the free-surface statistics' columns in 3-D; selection of every
// registered type by name, and the errors for unknown ones.

#include "../TestLattice.hpp"
#include "core/Error.hpp"
#include "functionObjects/Probes.hpp"
#include "functionObjects/SurgeFront.hpp"
#include "functionObjects/WaterHeight.hpp"
#include "io/TimeDirectory.hpp"
#include "kernel/KernelSetup.hpp"
#include "motion/MovingWalls.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

namespace fs = std::filesystem;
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

TEST(Probes, threeDimensionsALinearFieldAtACellCentreOfALattice)
{
    // p = 100 + G.r and U = A r on a 6 x 6 x 6 lattice (L0 = 0.01): at the centre of a cell
    // the neighbours within R = 2.1 L0 lie symmetrically about the probe, so the weighted
    // means are the fields' values there; a dummy particle with another pressure is left out
    // (A is invertible: det = 23)
    ParticleSet p = test::lattice3(6, 6, 6, 0.01);
    const Vector G(1000, -2000, 3000);
    Eigen::Matrix3d A;
    A << 1, 2, 0, //
        0, -1, 3, //
        4, 0, 1;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.pressure[i] = 100 + G.dot(p.position[i]);
        p.velocity[i] = A * p.position[i];
    }
    const Vector x(0.025, 0.025, 0.025);
    p.add(x + Vector(0.001, 0, 0), ParticleType::dummy, 999);
    p.pressure.back() = 1e6;
    const auto [pressure, velocity] = functionObjects::Probes::sample(p, x, 0.021);
    EXPECT_NEAR(pressure, 100 + G.dot(x), 1e-9 * (100 + G.dot(x)));
    EXPECT_NEAR((velocity - A * x).norm(), 0, 1e-12);
    // off the centre along z only, the neighbourhood is still symmetric in x and y: the mean
    // of x and y is exact there, that of z is not (the sphere cuts the layers unevenly)
    const Vector y(0.025, 0.025, 0.022);
    const Vector meanPosition = functionObjects::Probes::sample(p, y, 0.021).second;
    const Eigen::Matrix3d Ainverse = A.inverse();
    const Vector mean = Ainverse * meanPosition; // U = A r: A^-1 <U> = <r>
    EXPECT_NEAR(mean.x(), y.x(), 1e-12);
    EXPECT_NEAR(mean.y(), y.y(), 1e-12);
    EXPECT_GT(std::abs(mean.z() - y.z()), 1e-5);
}

TEST(SurgeFront, largestXNearTheFloorIgnoringSprayAndHighParticles)
{
    ParticleSet p = test::lattice(10, 5, 0.01); // x up to 0.09, y up to 0.04
    std::fill(p.numberDensity.begin(), p.numberDensity.end(), 6.0);
    p.add(Vector(0.30, 0.005, 0), ParticleType::fluid, 50); // spray: low number density
    p.numberDensity.back() = 1.0;
    p.add(Vector(0.20, 0.5, 0), ParticleType::fluid, 51);   // high above the floor
    p.numberDensity.back() = 6.0;
    EXPECT_DOUBLE_EQ(functionObjects::SurgeFront::front(p, 0.0, 0.02, 3.0, 1), 0.09);
}

TEST(SurgeFront, threeDimensionsMeasuresHeightAlongZ)
{
    // a block 10 x 4 x 5 (x up to 0.09, y up to 0.03, z up to 0.04), z vertical
    ParticleSet p = test::lattice3(10, 4, 5, 0.01);
    std::fill(p.numberDensity.begin(), p.numberDensity.end(), 20.0);
    p.add(Vector(0.30, 0.01, 0.005), ParticleType::fluid, 200); // spray
    p.numberDensity.back() = 1.0;
    p.add(Vector(0.20, 0.01, 0.5), ParticleType::fluid, 201);  // high above the floor (z)
    p.numberDensity.back() = 20.0;
    p.add(Vector(0.15, 0.5, 0.005), ParticleType::fluid, 202); // far along y, on the floor
    p.numberDensity.back() = 20.0;
    EXPECT_DOUBLE_EQ(functionObjects::SurgeFront::front(p, 0.0, 0.02, 3.0, 2), 0.15);
    // with y taken as the vertical the same particles give another front: z is what counts
    EXPECT_DOUBLE_EQ(functionObjects::SurgeFront::front(p, 0.0, 0.02, 3.0, 1), 0.20);
    // a front running towards -x: the smallest x of the same particles (z vertical)
    p.add(Vector(-0.05, 0.02, 0.01), ParticleType::fluid, 203);
    p.numberDensity.back() = 20.0;
    p.add(Vector(-0.4, 0.02, 0.3), ParticleType::fluid, 204); // too high
    p.numberDensity.back() = 20.0;
    EXPECT_DOUBLE_EQ(functionObjects::SurgeFront::front(p, 0.0, 0.02, 3.0, 2, 0, -1), -0.05);
}

TEST(WaterHeight, aVerticalGaugeAtXYIn3DAndAtXIn2D)
{
    // 3-D: a block 6 x 6 x 8 at L0 = 0.01 (top particles at z = 0.07), and one column
    // 3 particles higher at (x, y) = (0.02, 0.03)
    ParticleSet p = test::lattice3(6, 6, 8, 0.01);
    for (int k = 8; k < 11; ++k) p.add(Vector(0.02, 0.03, k * 0.01), ParticleType::fluid, 0);
    std::fill(p.numberDensity.begin(), p.numberDensity.end(), 20.0);
    p.add(Vector(0.04, 0.04, 0.3), ParticleType::fluid, 0); // spray: left out
    p.numberDensity.back() = 1.0;
    using functionObjects::WaterHeight;
    EXPECT_NEAR(WaterHeight::height(p, Vector(0.02, 0.03, 0), 0, 10, 0.01, 3), 0.105, 1e-12);
    EXPECT_NEAR(WaterHeight::height(p, Vector(0.045, 0.01, 0), 0, 10, 0.01, 3), 0.075, 1e-12);
    EXPECT_NEAR(WaterHeight::height(p, Vector(0.02, 0.045, 0), 0, 10, 0.01, 3), 0.075, 1e-12)
        << "the high column is 1.5 L0 away along y";
    EXPECT_EQ(WaterHeight::height(p, Vector(0.5, 0.03, 0), 0, 10, 0.01, 3), 0.0) << "dry";
    EXPECT_NEAR(WaterHeight::height(p, Vector(0.02, 0.03, 0), 0.02, 10, 0.01, 3), 0.085, 1e-12)
        << "above a floor at z = 0.02";
    // 2-D: a 6 x 8 block, heights along y, the gauge a band in x
    ParticleSet q = test::lattice(6, 8, 0.01);
    std::fill(q.numberDensity.begin(), q.numberDensity.end(), 6.0);
    EXPECT_NEAR(WaterHeight::height(q, Vector(0.03, 0, 0), 0, 3, 0.01, 2), 0.075, 1e-12);
}

namespace {

/// A case with a controlDict holding functions { functions }, a time and a kernel for it, and
/// a floating body (the first 5 particles of a 5 x 5 lattice, region box).
struct FunctionObjectCase
{
    io::Case caseDir;
    io::Dictionary controlDict;
    io::Time time;
    kernel::Kernel kernel;
    motion::MovingWalls walls;
    functionObjects::RunInfo run{caseDir, time, kernel, {}, &walls};

    FunctionObjectCase(const std::string& name, const std::string& functions, int dimension = 2)
        : caseDir(write(name, functions)), controlDict(caseDir.readDict("system/controlDict")),
          time(caseDir, {0, "0"}),
          kernel(kernel::readKernel(io::Dictionary::parse("kernel koshizukaOka;", "mpsSchemes",
                                                          "system/mpsSchemes"),
                                    0.01, dimension)),
          walls(caseDir, io::readTimeDirectory(caseDir.root(), "0"),
                motion::MovingWalls::BodyContext{kernel, 1000, 1e-6, Vector(0, -9.81, 0)})
    {
    }

    static fs::path write(const std::string& name, const std::string& functions)
    {
        const fs::path root = fs::path(MPS_TEST_TMP) / "functionObjects" / name;
        fs::remove_all(root);
        fs::create_directories(root / "system");
        fs::create_directories(root / "0");
        // what forces reads: the regions' particles (the first 5 of a lattice as walls), rho, g
        fs::create_directories(root / "constant");
        std::ofstream(root / "constant" / "particleRegions")
            << "regions { tank { type tank; wall (0 5); dummy (5 0); fluid (5 20); }\n"
            << "          box { type solidBox; wall (0 5); dummy (5 0); fluid (0 0); } }\n";
        std::ofstream(root / "constant" / "motionProperties")
            << "box { regions (box); sixDoFRigidBodyMotionCoeffs { rho 500; } }\n";
        ParticleSet initial = test::lattice(5, 5, 0.01);
        for (int i = 0; i < 5; ++i) initial.type[i] = ParticleType::wall;
        io::writeTimeDirectory(root, "0", initial, {0, 0, 0}, io::WriteFormat::ascii, 8);
        std::ofstream(root / "constant" / "transportProperties") << "rho 1000;\nnu 1e-6;\n";
        std::ofstream(root / "constant" / "g") << "value (0 -9.81 0);\n";
        std::ofstream(root / "system" / "controlDict")
            << "startFrom startTime;\nstartTime 0;\nendTime 1;\ndeltaT 0.1;\nwriteInterval 1;\n"
            << "functions\n{\n" << functions << "}\n";
        return root;
    }
};

/// An entry for each registered type, with the entries it requires.
const std::map<word, std::string> minimalEntries{
    {"forces", "type forces; regions (tank);"},
    {"probes", "type probes; probeLocations ((0.02 0.02 0));"},
    {"pressureSensor", "type pressureSensor; sensors ((0.05 0.02 0)); normal (-1 0 0); size 0.02;"},
    {"surgeFront", "type surgeFront;"},
    {"waterHeight", "type waterHeight; gauges (0.02);"},
    {"freeSurfaceStatistics", "type freeSurfaceStatistics;"},
    {"sixDoFRigidBodyState", "type sixDoFRigidBodyState;"},
};

/// The message of the FatalError (or FatalIOError) that f throws.
template <class F>
std::string errorMessage(F f)
{
    try
    {
        f();
    }
    catch (const FatalIOError& e)
    {
        return e.message();
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(FunctionObjectSelection, everyRegisteredTypeIsSelectedByNameAndWritesARow)
{
    std::string functions;
    for (const auto& type : functionObjects::functionObjects().names())
    {
        ASSERT_TRUE(minimalEntries.count(type)) << "no test entry for function object " << type;
        functions += "    my" + type + " { " + minimalEntries.at(type) + " }\n";
    }
    FunctionObjectCase c("everyType", functions);
    const io::Dictionary& entries = c.controlDict.subDict("functions");
    const ParticleSet particles = test::lattice(5, 5, 0.01);
    for (const auto& type : functionObjects::functionObjects().names())
    {
        const auto object = functionObjects::functionObjects().select(entries.subDict("my" + type),
                                                                      "type", "my" + type, c.run);
        ASSERT_NE(object, nullptr) << type;
        EXPECT_EQ(object->name(), "my" + type);
        object->write(particles);
        // every file of its output ends with the row at time 0 (rows are flushed)
        const fs::path dir = c.caseDir.path("postProcessing/my" + type + "/0");
        ASSERT_TRUE(fs::is_directory(dir)) << type;
        for (const auto& file : fs::directory_iterator(dir))
        {
            std::ifstream in(file.path());
            std::string line, last;
            while (std::getline(in, line)) last = line;
            EXPECT_EQ(last.substr(0, 2), "0 ") << file.path();
        }
    }
    EXPECT_EQ(functionObjects::FunctionObjectList(c.controlDict, c.run).size(),
              minimalEntries.size());
}

TEST(FreeSurfaceStatistics, threeDimensionsSurfaceHeightPerColumnInXAndY)
{
    // a block 6 x 6 x 10 at L0 = 0.01 (top layer at z = 0.09) and a column 5 particles higher
    // at (0.0, 0.0); flagged: the top layer (36) and the high column's top; at (0.03, 0.03) a
    // particle 2 layers below the top (within depth 3 L0: surface) and one 5 layers below
    // (misflagged); at (0.0, 0.03) one 2 layers below the top: its height is that of the
    // columns within one cell in x and in y, the block's, not the high column's 3 cells away
    // in y (which would make it 7 L0 deep, as in 2-D where y is no column index). Misflagged:
    // the deep one and the 4 top-layer particles within a cell of the high column, under it
    FunctionObjectCase c("statistics3D", "    stats { type freeSurfaceStatistics; }\n", 3);
    ParticleSet p = test::lattice3(6, 6, 10, 0.01);
    const std::size_t block = p.size();
    for (int k = 10; k < 15; ++k) p.add(Vector(0, 0, k * 0.01), ParticleType::fluid, 0);
    auto at = [&](const Vector& r) {
        for (std::size_t i = 0; i < block; ++i)
            if ((p.position[i] - r).norm() < 1e-9) return i;
        ADD_FAILURE() << "no particle at " << r.transpose();
        return std::size_t(0);
    };
    for (std::size_t i = 0; i < block; ++i) p.freeSurface[i] = p.position[i].z() > 0.085;
    p.freeSurface[at(Vector(0.03, 0.03, 0.07))] = 1;
    p.freeSurface[at(Vector(0.03, 0.03, 0.04))] = 1;
    p.freeSurface[at(Vector(0.0, 0.03, 0.07))] = 1;
    p.freeSurface.back() = 1; // the high column's top
    p.add(Vector(0.03, 0.03, 0.5), ParticleType::wall, 0); // not fluid: not counted
    const auto stats = functionObjects::functionObjects().select(
        c.controlDict.subDict("functions").subDict("stats"), "type", "stats", c.run);
    stats->write(p);
    std::ifstream in(c.caseDir.path("postProcessing/stats/0/freeSurfaceStatistics.dat"));
    std::string line, last;
    while (std::getline(in, line)) last = line;
    EXPECT_EQ(last, "0 365 40 5");
}

TEST(FunctionObjectSelection, unknownTypeIsAnErrorListingTheTypes)
{
    FunctionObjectCase c("unknownType", "    probes { type sensor; }\n");
    EXPECT_EQ(errorMessage([&] { functionObjects::FunctionObjectList(c.controlDict, c.run); }),
              "Unknown type 'sensor' in dictionary \"system/controlDict/functions/probes\"\n\n"
              "Valid type words are :\n7\n(\n    forces\n    freeSurfaceStatistics\n    pressureSensor\n"
              "    probes\n    sixDoFRigidBodyState\n"
              "    surgeFront\n    waterHeight\n)\n");
}

TEST(FunctionObjectSelection, onlyTheNamedEntryOrAnErrorListingTheNames)
{
    FunctionObjectCase c("only", "    front { type surgeFront; }\n"
                                 "    stats { type freeSurfaceStatistics; }\n");
    EXPECT_EQ(functionObjects::FunctionObjectList(c.controlDict, c.run, "stats").size(), 1u);
    EXPECT_FALSE(fs::exists(c.caseDir.path("postProcessing/front")));
    EXPECT_EQ(errorMessage([&] {
                  functionObjects::FunctionObjectList(c.controlDict, c.run, "nonexistent");
              }),
              "Unknown function object 'nonexistent' in dictionary "
              "\"system/controlDict/functions\"\n\nValid function object words are :\n2\n(\n"
              "    front\n    stats\n)\n");
}

TEST(FunctionObjectPoints, aProbeSensorOrGaugeOutsideEveryParticleIsWarnedOfOnce)
{
    // the particles: a 6 x 8 block at L0 = 0.01 m, (0 0) to (0.05 0.07); a probe inside, one
    // beyond the block in x; a gauge above the block (its height not checked) and one beside it
    FunctionObjectCase c("pointsOutside",
                         "    p { type probes; probeLocations ((0.02 0.02 0) (0.3 0.02 0)); }\n"
                         "    h { type waterHeight; gauges (0.03 -0.2); }\n");
    functionObjects::FunctionObjectList list(c.controlDict, c.run);
    const ParticleSet particles = test::lattice(6, 8, 0.01);
    testing::internal::CaptureStderr();
    list.write(particles);
    list.write(particles);
    const std::string said = testing::internal::GetCapturedStderr();
    const std::string file = (c.caseDir.root() / "system" / "controlDict").string();
    EXPECT_EQ(said,
              "\n--> WARNING: probe 1 of p at (0.3 0.02 0) lies outside every particle (they span "
              "(0 0 0) to (0.05 0.07 0)): there is nothing there to sample\n    file: " + file +
                  ", line 8\n\n"
              "\n--> WARNING: gauge 1 of h at (-0.2 0 0) lies outside every particle (they span "
              "(0 0 0) to (0.05 0.07 0)): there is nothing there to sample\n    file: " + file +
                  ", line 9\n\n");
}
