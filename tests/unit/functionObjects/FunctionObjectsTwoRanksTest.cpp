// The function objects on two ranks (run under mpirun -np 2, tests/unit/parallel/runMPI.sh):
// each rank holds a part of one jittered lattice, computes its partial results and reduces
// them; the rows rank 0 writes are those of the serial evaluation of the whole lattice. The
// water heights, the surge front and the free-surface counts (extremes and counts: exact)
// byte for byte; the probes' and sensors' weighted means (sums added in another order: equal
// to rounding, 1e-16 of the value) to one unit in the last digit written (8 significant
// digits). The parts: a horizontal cut (a column's top is on the other rank than the
// particles below it; the water height of the lower rank alone would be the cut's), and
// particles dealt by id parity (every probe, sensor face and column shared), in 2-D and 3-D.

#include "../TestLattice.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "kernel/KernelSetup.hpp"
#include "parallel/Communicator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace mps;
using parallel::Communicator;

namespace {

constexpr scalar L0 = 0.01;

/// Every rank's communicator (MPI started by main).
const Communicator& world()
{
    static const Communicator comm = Communicator::world();
    return comm;
}

/// How the lattice is shared between the two ranks.
enum class Split
{
    horizontalCut, ///< rank 0 below the middle height, rank 1 above
    idParity       ///< rank 0 the even ids, rank 1 the odd
};

struct Layout
{
    int dimension;
    Split split;
};

void PrintTo(const Layout& layout, std::ostream* os)
{
    *os << layout.dimension << "-D, "
        << (layout.split == Split::horizontalCut ? "cut horizontally" : "dealt by id parity");
}

/// A jittered block of fluid (the same on every rank: a fixed seed) on a floor row of wall
/// particles, with fields from the position: p hydrostatic, U a shear, n at n0 but for spray
/// at the block's right edge, the top layer and some interior particles (misflagged) on the
/// surface.
ParticleSet block(int dimension, scalar n0)
{
    ParticleSet p = dimension == 2 ? test::lattice(24, 14, L0, 0.2, 7)
                                   : test::lattice3(12, 8, 10, L0, 0.2, 7);
    const int up = dimension == 2 ? 1 : 2;
    const scalar top = (dimension == 2 ? 13 : 9) * L0;
    // the floor: a row (2-D) or a layer (3-D) of wall particles one L0 below the block
    const int nx = dimension == 2 ? 24 : 12, ny = dimension == 2 ? 1 : 8;
    const label fluid = static_cast<label>(p.size());
    for (int k = 0; k < ny; ++k)
        for (int i = 0; i < nx; ++i)
            p.add(dimension == 2 ? Vector(i * L0, -L0, 0) : Vector(i * L0, k * L0, -L0),
                  ParticleType::wall, fluid + nx * k + i);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const Vector& r = p.position[i];
        p.pressure[i] = 1000 * 9.81 * (top - r[up]) + 3.7 * r.x();
        p.velocity[i] = Vector(0.5 * r[up], -0.2 * r.x(), dimension == 3 ? 0.1 * r.y() : 0.0);
        p.numberDensity[i] = r.x() > 0.2 && dimension == 2 ? 0.3 * n0 : n0;
        p.freeSurface[i] = p.isFluid(i) && (r[up] > top - 0.5 * L0 || p.id[i] % 11 == 0);
    }
    return p;
}

/// The particles of p this rank holds.
ParticleSet part(const ParticleSet& p, const Layout& layout, int rank)
{
    const int up = layout.dimension == 2 ? 1 : 2;
    ParticleSet mine;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const int owner = layout.split == Split::horizontalCut ? (p.position[i][up] < 0.065 ? 0 : 1)
                                                               : static_cast<int>(p.id[i] % 2);
        if (owner != rank) continue;
        mine.add(p.position[i], p.type[i], p.id[i]);
        mine.pressure.back() = p.pressure[i];
        mine.velocity.back() = p.velocity[i];
        mine.numberDensity.back() = p.numberDensity[i];
        mine.freeSurface.back() = p.freeSurface[i];
    }
    return mine;
}

/// functions { } with every type, its probes, sensors (on the floor) and gauges across the
/// block, one of each dry.
std::string functions(int dimension)
{
    if (dimension == 2)
        return "    probes { type probes; fields (p U); probeLocations ((0.05 0.03 0) "
               "(0.11 0.064 0) (0.17 0.12 0) (0.9 0.9 0)); }\n"
               "    floor { type pressureSensor; sensors ((0.04 -0.005 0) (0.1 -0.005 0) "
               "(0.9 -0.005 0)); normal (0 1 0); size 0.05; }\n"
               "    heights { type waterHeight; gauges (0.03 0.105 0.18 0.5); }\n"
               "    front { type surgeFront; }\n"
               "    stats { type freeSurfaceStatistics; depth 3; }\n";
    return "    probes { type probes; fields (p U); probeLocations ((0.05 0.03 0.03) "
           "(0.06 0.035 0.064) (0.1 0.06 0.08) (0.9 0.9 0.9)); }\n"
           "    floor { type pressureSensor; sensors ((0.04 0.03 -0.005) (0.08 0.05 -0.005) "
           "(0.9 0.9 -0.005)); normal (0 0 1); size 0.05; }\n"
           "    heights { type waterHeight; gauges ((0.03 0.035 0) (0.06 0.02 0) (0.5 0.5 0)); }\n"
           "    front { type surgeFront; }\n"
           "    stats { type freeSurfaceStatistics; depth 3; }\n";
}

/// A case directory with a controlDict holding functions (written by rank 0; a collective).
fs::path writeCase(const std::string& name, const std::string& functions)
{
    const fs::path root = fs::path(MPS_TEST_TMP) / "functionObjectsTwoRanks" / name;
    if (world().master())
    {
        fs::remove_all(root);
        fs::create_directories(root / "system");
        fs::create_directories(root / "0");
        std::ofstream(root / "system" / "controlDict")
            << "startFrom startTime;\nstartTime 0;\nendTime 1;\ndeltaT 0.1;\nwriteInterval 1;\n"
            << "functions\n{\n" << functions << "}\n";
    }
    world().barrier();
    return root;
}

/// The numbers of a file's rows ('#' lines and vector parentheses left out).
std::vector<scalar> numbers(const fs::path& file)
{
    std::vector<scalar> values;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);)
    {
        if (line.empty() || line[0] == '#') continue;
        for (char& c : line)
            if (c == '(' || c == ')') c = ' ';
        std::istringstream row(line);
        for (scalar v; row >> v;) values.push_back(v);
    }
    return values;
}

std::string text(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

} // namespace

class FunctionObjectsTwoRanks : public ::testing::TestWithParam<Layout>
{
};

TEST_P(FunctionObjectsTwoRanks, rowsOfRankZeroAreTheSerialRowsOfTheWholeSet)
{
    ASSERT_EQ(world().size(), 2) << "run with mpirun -np 2";
    const Layout layout = GetParam();
    const kernel::Kernel kernel = kernel::readKernel(
        io::Dictionary::parse("kernel koshizukaOka;", "mpsSchemes", "system/mpsSchemes"), L0,
        layout.dimension);
    const ParticleSet whole = block(layout.dimension, kernel.n0());
    const std::string name = std::string(layout.dimension == 2 ? "2D" : "3D") +
                             (layout.split == Split::horizontalCut ? "cut" : "parity");

    const io::Case twoRanks(writeCase(name + "-twoRanks", functions(layout.dimension)));
    const io::Case serial(writeCase(name + "-serial", functions(layout.dimension)));

    // both ranks, each on its part
    {
        const io::Time time(twoRanks, {0, "0"});
        const functionObjects::RunInfo run{twoRanks, time, kernel, world()};
        functionObjects::FunctionObjectList list(time.controlDict(), run);
        const ParticleSet mine = part(whole, layout, world().rank());
        EXPECT_GT(mine.size(), 0u);
        EXPECT_LT(mine.size(), whole.size());
        list.write(mine);
    }
    world().barrier();
    if (!world().master()) return;

    // one rank without MPI, on every particle
    {
        const io::Time time(serial, {0, "0"});
        const functionObjects::RunInfo run{serial, time, kernel};
        functionObjects::FunctionObjectList(time.controlDict(), run).write(whole);
    }

    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(serial.path("postProcessing")))
    {
        if (!entry.is_regular_file()) continue;
        ++files;
        const fs::path relative = fs::relative(entry.path(), serial.root());
        const fs::path twin = twoRanks.root() / relative;
        ASSERT_TRUE(fs::exists(twin)) << relative;
        const std::string file = relative.filename().string();
        if (file != "p" && file != "U")
        {
            EXPECT_EQ(text(entry.path()), text(twin)) << relative;
            continue;
        }
        const std::vector<scalar> a = numbers(entry.path()), b = numbers(twin);
        ASSERT_EQ(a.size(), b.size()) << relative;
        for (std::size_t k = 0; k < a.size(); ++k)
        {
            const scalar magnitude = std::max(std::abs(a[k]), std::abs(b[k]));
            const scalar lastDigit =
                magnitude == 0 ? 0 : std::pow(10.0, std::floor(std::log10(magnitude)) - 7);
            EXPECT_LE(std::abs(a[k] - b[k]), lastDigit)
                << relative << " value " << k << ": " << a[k] << " (serial) " << b[k];
        }
    }
    EXPECT_EQ(files, 6u); // probes p and U, floor p, heights, front, stats
    // the comparison means something: the block is wet at some probes, gauges and sensors,
    // and some particles are misflagged
    const std::vector<scalar> stats =
        numbers(serial.path("postProcessing/stats/0/freeSurfaceStatistics.dat"));
    ASSERT_EQ(stats.size(), 4u);
    EXPECT_GT(stats[3], 0);
    EXPECT_GT(numbers(serial.path("postProcessing/heights/0/waterHeight.dat"))[1], 0);
    EXPECT_GT(numbers(serial.path("postProcessing/floor/0/p"))[1], 0);
}

INSTANTIATE_TEST_SUITE_P(
    Layouts, FunctionObjectsTwoRanks,
    ::testing::Values(Layout{2, Split::horizontalCut}, Layout{2, Split::idParity},
                      Layout{3, Split::horizontalCut}, Layout{3, Split::idParity}),
    [](const auto& info) {
        return std::string(info.param.dimension == 2 ? "twoD" : "threeD") +
               (info.param.split == Split::horizontalCut ? "HorizontalCut" : "IdParity");
    });

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    world(); // MPI_Init before any test; finalised at exit by MPIEnvironment
    const int failed = RUN_ALL_TESTS();
    // every rank's verdict decides the exit status of both
    return world().max(static_cast<label>(failed)) != 0 ? 1 : 0;
}
