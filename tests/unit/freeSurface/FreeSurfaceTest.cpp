// Free-surface detectors: the paper's Tab. 1 arcs, lattice blocks, jitter, isolated particles;
// thin sheets free on both sides and lying on a wall (issue 15), for every detector.

#include "../TestLattice.hpp"
#include "core/Error.hpp"
#include "freeSurface/ArcSurface.hpp"
#include "freeSurface/FreeSurfaceLee2011.hpp"
#include "freeSurface/FreeSurfaceMarrone2010.hpp"
#include "freeSurface/FreeSurfaceTsukamoto2016.hpp"
#include "freeSurface/NumberDensitySurface.hpp"
#include "kernel/KoshizukaOkaWeight.hpp"
#include "neighbours/CellList.hpp"
#include "operators/Operators.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <numbers>
#include <random>

using namespace mps;
using freeSurface::Arc;

namespace {
constexpr scalar pi = std::numbers::pi;
constexpr scalar L0 = 0.01;

/// The kernel of every test here: w = re/r - 1, re = 2.1 L0 for all three radii, 2-D.
const kernel::Kernel& testKernel()
{
    static const kernel::Kernel k(std::make_unique<kernel::KoshizukaOkaWeight>(), 2.1 * L0,
                                  2.1 * L0, 2.1 * L0, L0, 2);
    return k;
}

/// The same in 3-D.
const kernel::Kernel& testKernel3()
{
    static const kernel::Kernel k(std::make_unique<kernel::KoshizukaOkaWeight>(), 2.1 * L0,
                                  2.1 * L0, 2.1 * L0, L0, 3);
    return k;
}

/// The surface flags of p (its number density computed first) with the kernel's radius.
std::vector<std::uint8_t> detect(const freeSurface::FreeSurfaceDetector& detector, ParticleSet& p,
                                 const kernel::Kernel& k = testKernel())
{
    NeighbourList list;
    CellList(k.dimension()).build(p, k.maxRadius(), list);
    kernel::PairWeights w;
    k.weigh(list, w);
    operators::numberDensity(p, list, w.numberDensity, p.numberDensity);
    std::vector<std::uint8_t> surface;
    detector.detect(p, list, p.numberDensity, surface);
    return surface;
}

scalar n0() { return testKernel().n0(); }

/// The detectors compared here, with their default coefficients.
const std::vector<std::string> detectorNames{"arc", "numberDensity", "Lee2011", "Tsukamoto2016",
                                             "Marrone2010"};

std::unique_ptr<freeSurface::FreeSurfaceDetector> makeDetector(const std::string& name)
{
    if (name == "arc") return std::make_unique<freeSurface::ArcSurface>(L0, 0.0, 0.97, n0());
    if (name == "numberDensity")
        return std::make_unique<freeSurface::NumberDensitySurface>(0.97, n0());
    if (name == "Lee2011")
        return std::make_unique<freeSurface::FreeSurfaceLee2011>(testKernel(), 0.97, 0.85, 0.0);
    if (name == "Tsukamoto2016")
        return std::make_unique<freeSurface::FreeSurfaceTsukamoto2016>(testKernel(), 0.97, 0.2);
    return std::make_unique<freeSurface::FreeSurfaceMarrone2010>(testKernel(), 0.2, 0.75,
                                                                 1.05 * L0);
}
} // namespace

TEST(ArcUnion, paperTable1)
{
    // particle 3: covered (0, 0.861 pi) -> surface
    EXPECT_FALSE(freeSurface::coversCircle(
        {{0, 0.367 * pi}, {0.228 * pi, 0.706 * pi}, {0.617 * pi, 0.861 * pi}}, 0));
    // particle 7: covered (0, 2.11 pi) -> inner
    EXPECT_TRUE(freeSurface::coversCircle({{0, 0.417 * pi},
                                           {0.367 * pi, 0.711 * pi},
                                           {0.644 * pi, 0.989 * pi},
                                           {0.906 * pi, 1.311 * pi},
                                           {1.278 * pi, 1.678 * pi},
                                           {1.561 * pi, 1.844 * pi},
                                           {1.756 * pi, 2.11 * pi}},
                                          0));
}

TEST(ArcUnion, wrapsAndTolerance)
{
    EXPECT_TRUE(freeSurface::coversCircle({{-0.5, 3.0}, {2.9, 5.9}}, 0));
    EXPECT_FALSE(freeSurface::coversCircle({{0, 3.0}, {3.01, 2 * pi}}, 0));
    EXPECT_TRUE(freeSurface::coversCircle({{0, 3.0}, {3.01, 2 * pi}}, 0.02));
    EXPECT_FALSE(freeSurface::coversCircle({}, 0));
}

class SurfaceDetectors : public ::testing::TestWithParam<std::string>
{
protected:
    std::unique_ptr<freeSurface::FreeSurfaceDetector> detector() const
    {
        return makeDetector(GetParam());
    }
};

TEST_P(SurfaceDetectors, latticeBlockRimFlaggedInteriorNot)
{
    const int n = 12;
    ParticleSet p = test::lattice(n, n, L0);
    const auto surface = detect(*detector(), p);
    for (int k = 0; k < n * n; ++k)
    {
        if (!test::interior(k, n, n, 1))
        {
            EXPECT_TRUE(surface[k]) << "rim " << k;
        }
        if (test::interior(k, n, n, 3))
        {
            EXPECT_FALSE(surface[k]) << "interior " << k;
        }
    }
    EXPECT_TRUE(surface[0]);         // corners
    EXPECT_TRUE(surface[n * n - 1]);
}

TEST_P(SurfaceDetectors, isolatedAndOneSidedParticlesAreSurface)
{
    ParticleSet p;
    p.add(Vector(0, 0, 0), ParticleType::fluid, 0);                 // alone
    p.add(Vector(1, 0, 0), ParticleType::fluid, 1);                 // neighbours on one side
    for (int j = -2; j <= 2; ++j)
        for (int i = 1; i <= 2; ++i) p.add(Vector(1 + i * L0, j * L0, 0), ParticleType::wall, 2);
    const auto surface = detect(*detector(), p);
    EXPECT_TRUE(surface[0]);
    EXPECT_TRUE(surface[1]);
}

INSTANTIATE_TEST_SUITE_P(AllDetectors, SurfaceDetectors, ::testing::ValuesIn(detectorNames),
                         [](const auto& info) { return info.param; });

TEST(ArcSurface, jitteredBlockInteriorStaysInner)
{
    const int n = 14;
    for (unsigned seed = 1; seed <= 5; ++seed)
    {
        ParticleSet p = test::lattice(n, n, L0, 0.1, seed);
        const auto surface = detect(freeSurface::ArcSurface(L0, 0.0, 0.97, n0()), p);
        for (int k = 0; k < n * n; ++k)
            if (test::interior(k, n, n, 1))
            {
                EXPECT_FALSE(surface[k]) << "seed " << seed << " particle " << k;
            }
    }
}

// The detector finds the arcs' ends by rotation and compares pseudo-angles; the paper's
// construction in radians (centre atan2, half-width acos(d / 2R), coversCircle) must give the
// same flag for every particle of strongly jittered blocks, with and without a gap tolerance.
TEST(ArcSurface, pseudoAnglesAgreeWithTheArcsInRadians)
{
    const int n = 16;
    long surfaceFlags = 0, compared = 0;
    for (const scalar tolerance : {0.0, 0.05})
        for (unsigned seed = 1; seed <= 8; ++seed)
        {
            ParticleSet p = test::lattice(n, n, L0, 0.35, seed);
            const freeSurface::ArcSurface arc(L0, tolerance, 0.97, n0());
            const auto surface = detect(arc, p);
            NeighbourList list;
            CellList(2).build(p, testKernel().maxRadius(), list);
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                std::vector<Arc> arcs;
                for (std::size_t k = list.begin(i); k < list.end(i); ++k)
                {
                    const scalar d = list.distance[k];
                    if (d >= 2 * L0) continue;
                    const Vector r = p.position[list.index[k]] - p.position[i];
                    const scalar centre = std::atan2(r.y(), r.x());
                    const scalar halfWidth = std::acos(d / (2 * L0));
                    arcs.emplace_back(centre - halfWidth, centre + halfWidth);
                }
                const bool expected = !freeSurface::coversCircle(arcs, tolerance);
                EXPECT_EQ(surface[i] != 0, expected)
                    << "seed " << seed << " particle " << i << " tolerance " << tolerance;
                surfaceFlags += expected;
                ++compared;
            }
        }
    // the jitter opens gaps inside the blocks too: the comparison covers both answers
    EXPECT_GT(surfaceFlags, 4 * 16 * 4 * 2);
    EXPECT_LT(surfaceFlags, compared / 2);
}

TEST(ArcSurface, candidateThresholdKeepsCompressedRimInner)
{
    // the top row of a block pressed down to half a spacing above the next: compressed
    // (n* > n0) but with its upper half-circle open
    const int n = 12;
    ParticleSet p = test::lattice(n, n, L0);
    const scalar top = p.position[n * n - 1].y();
    for (auto& x : p.position)
        if (x.y() > top - 0.5 * L0) x.y() -= 0.5 * L0;
    const auto arcAlone = detect(freeSurface::ArcSurface(L0, 0.0, 0.97, n0()), p);
    const auto twoStage = detect(freeSurface::ArcSurface(L0, 0.0, 0.97, n0(), 0.97), p);
    for (int i = 2; i < n - 2; ++i)
    {
        const int k = (n - 1) * n + i;
        ASSERT_GT(p.numberDensity[k], 1.2 * n0()) << "precondition: the row is compressed";
        EXPECT_TRUE(arcAlone[k]) << k;   // the arc method alone: surface, p = 0
        EXPECT_FALSE(twoStage[k]) << k;  // n* >= beta n0: inner, the PPE gives it its pressure
    }
    // below the threshold the arcs still decide: the block's lower corners stay surface
    EXPECT_TRUE(twoStage[0]);
    EXPECT_TRUE(twoStage[n - 1]);
}

namespace {

/// Outer rows flagged (hits) and inner rows flagged (false surface) in the middle columns.
struct SheetCounts
{
    int outerFlagged = 0, outer = 0, innerFlagged = 0, inner = 0;
    int wallFlagged = 0, wall = 0;            ///< walls under the sheet (sheet on a wall)
    int bareWallFlagged = 0, bareWall = 0;    ///< walls with no fluid above (sheet on a wall)
};

constexpr int sheetLength = 40; ///< particles along x
constexpr int margin = 3;       ///< columns at either end left out (the sheet's ends)

/// A sheet `rows` particles thick, free above and below, jittered by jitter L0.
SheetCounts freeSheet(const freeSurface::FreeSurfaceDetector& detector, int rows, scalar jitter,
                      unsigned seed)
{
    ParticleSet p = test::lattice(sheetLength, rows, L0, jitter, seed);
    const auto surface = detect(detector, p);
    SheetCounts c;
    for (int j = 0; j < rows; ++j)
        for (int i = margin; i < sheetLength - margin; ++i)
        {
            const bool flagged = surface[j * sheetLength + i];
            if (j == 0 || j == rows - 1)
            {
                ++c.outer;
                c.outerFlagged += flagged;
            }
            else
            {
                ++c.inner;
                c.innerFlagged += flagged;
            }
        }
    return c;
}

constexpr int wallOverhang = 8; ///< wall columns beyond each end of the sheet

/// A sheet `rows` particles thick lying on a wall row (y = 0) with two dummy rows below;
/// the wall runs wallOverhang columns beyond each end. Only the fluid is jittered.
SheetCounts sheetOnWall(const freeSurface::FreeSurfaceDetector& detector, int rows,
                        scalar jitter, unsigned seed)
{
    ParticleSet p;
    std::mt19937 random(seed);
    std::uniform_real_distribution<scalar> u(-jitter, jitter);
    for (int j = 1; j <= rows; ++j)
        for (int i = 0; i < sheetLength; ++i)
            p.add(Vector((i + u(random)) * L0, (j + u(random)) * L0, 0), ParticleType::fluid, 0);
    const std::size_t walls = p.size();
    for (int j = 0; j >= -2; --j)
        for (int i = -wallOverhang; i < sheetLength + wallOverhang; ++i)
            p.add(Vector(i * L0, j * L0, 0), j == 0 ? ParticleType::wall : ParticleType::dummy, 0);
    const auto surface = detect(detector, p);
    SheetCounts c;
    for (int j = 1; j <= rows; ++j)
        for (int i = margin; i < sheetLength - margin; ++i)
        {
            const bool flagged = surface[(j - 1) * sheetLength + i];
            if (j == rows)
            {
                ++c.outer;
                c.outerFlagged += flagged;
            }
            else
            {
                ++c.inner;
                c.innerFlagged += flagged;
            }
        }
    const int wallColumns = sheetLength + 2 * wallOverhang;
    for (int k = 0; k < wallColumns; ++k)
    {
        const int i = k - wallOverhang;
        const bool flagged = surface[walls + k];
        if (i >= margin && i < sheetLength - margin)
        {
            ++c.wall;
            c.wallFlagged += flagged;
        }
        // no fluid within 3 L0 horizontally (and not the wall row's own ends)
        if ((i < -margin || i >= sheetLength + margin) && k > 1 && k < wallColumns - 2)
        {
            ++c.bareWall;
            c.bareWallFlagged += flagged;
        }
    }
    for (std::size_t k = walls + wallColumns; k < p.size(); ++k)
        EXPECT_FALSE(surface[k]) << "dummy " << k;
    return c;
}

/// The sum of the counts over seeds 1..5.
template <class Sheet>
SheetCounts overSeeds(Sheet sheet, const freeSurface::FreeSurfaceDetector& detector, int rows,
                      scalar jitter)
{
    SheetCounts sum;
    for (unsigned seed = 1; seed <= (jitter > 0 ? 5u : 1u); ++seed)
    {
        const SheetCounts c = sheet(detector, rows, jitter, seed);
        sum.outerFlagged += c.outerFlagged;
        sum.outer += c.outer;
        sum.innerFlagged += c.innerFlagged;
        sum.inner += c.inner;
        sum.wallFlagged += c.wallFlagged;
        sum.wall += c.wall;
        sum.bareWallFlagged += c.bareWallFlagged;
        sum.bareWall += c.bareWall;
    }
    return sum;
}

} // namespace

TEST(ThinSheets, everyDetectorFlagsOnlyTheOuterRowsOfLatticeSheets)
{
    for (const auto& name : detectorNames)
    {
        SCOPED_TRACE(name);
        const auto detector = makeDetector(name);
        for (const int rows : {3, 4, 6})
        {
            SCOPED_TRACE(std::to_string(rows) + " rows");
            const SheetCounts free = overSeeds(freeSheet, *detector, rows, 0.0);
            EXPECT_EQ(free.outerFlagged, free.outer);
            EXPECT_EQ(free.innerFlagged, 0);
            const SheetCounts onWall = overSeeds(sheetOnWall, *detector, rows, 0.0);
            EXPECT_EQ(onWall.outerFlagged, onWall.outer) << "the top row";
            EXPECT_EQ(onWall.innerFlagged, 0) << "the rows below it";
            EXPECT_EQ(onWall.wallFlagged, 0) << "walls under the sheet";
            EXPECT_EQ(onWall.bareWallFlagged, onWall.bareWall) << "walls with no fluid above";
        }
    }
}

namespace {

/// A count against the one docs/method.md tabulates: a tabulated zero exactly; otherwise within
/// 10 % of it plus 2 particles. The sheets' jitter comes from std::mt19937 (fixed by the
/// standard) through std::uniform_real_distribution (not fixed: another standard library
/// jitters otherwise), so the counts are exact here and the margin is for other libraries.
void expectTabulated(int count, int tabulated, const std::string& what)
{
    if (tabulated == 0)
        EXPECT_EQ(count, 0) << what;
    else
        EXPECT_NEAR(count, tabulated, 0.1 * tabulated + 2) << what << " (tabulated " << tabulated
                                                           << ")";
}

/// docs/method.md's counts for one detector (five seeds, jitter 0.1 L0): outer rows flagged
/// and inner rows flagged of the free sheets 3, 4 and 6 rows thick (of 340 outer and 170, 340,
/// 680 inner), and of the sheet 3 rows thick on a wall: top row (of 170), rows below (of 340),
/// walls under the sheet (of 170), bare walls (of 30).
struct TabulatedCounts
{
    std::string detector;
    int outer[3], inner[3];
    int top, below, wallsUnder, bareWalls;
};

const std::vector<TabulatedCounts> tabulatedCounts{
    {"numberDensity", {340, 340, 340}, {51, 73, 150}, 170, 77, 12, 30},
    {"arc", {340, 340, 340}, {0, 0, 0}, 170, 0, 12, 30},
    {"Lee2011", {339, 340, 340}, {46, 14, 29}, 169, 10, 0, 30},
    {"Tsukamoto2016", {340, 340, 340}, {0, 0, 0}, 170, 0, 0, 30},
    {"Marrone2010", {340, 340, 340}, {0, 0, 0}, 170, 0, 0, 30},
};

} // namespace

TEST(ThinSheets, jitteredCountsOfEveryDetector)
{
    // docs/method.md's table, every detector: the number-density criteria misflag some inner
    // rows (numberDensity a third of the 3-row sheet's middle row, Lee2011 fewer and one
    // outer particle missed), the geometric ones none; arc's walls are judged by number density
    ASSERT_EQ(tabulatedCounts.size(), detectorNames.size());
    for (const auto& t : tabulatedCounts)
    {
        SCOPED_TRACE(t.detector);
        const auto detector = makeDetector(t.detector);
        const int rowsOf[3] = {3, 4, 6};
        for (int r = 0; r < 3; ++r)
        {
            const int rows = rowsOf[r];
            const SheetCounts c = overSeeds(freeSheet, *detector, rows, 0.1);
            std::cout << t.detector << ", free sheet " << rows << " rows: outer "
                      << c.outerFlagged << "/" << c.outer << ", inner " << c.innerFlagged << "/"
                      << c.inner << "\n";
            ASSERT_EQ(c.outer, 5 * 2 * (sheetLength - 2 * margin));
            ASSERT_EQ(c.inner, 5 * (rows - 2) * (sheetLength - 2 * margin));
            const std::string sheet = "free sheet of " + std::to_string(rows) + " rows";
            expectTabulated(c.outer - c.outerFlagged, c.outer - t.outer[r],
                            sheet + ": outer particles missed");
            expectTabulated(c.innerFlagged, t.inner[r], sheet + ": inner particles flagged");
        }
        const SheetCounts w = overSeeds(sheetOnWall, *detector, 3, 0.1);
        std::cout << t.detector << ", sheet of 3 rows on a wall: top " << w.outerFlagged << "/"
                  << w.outer << ", below " << w.innerFlagged << "/" << w.inner
                  << ", walls under " << w.wallFlagged << "/" << w.wall << ", bare walls "
                  << w.bareWallFlagged << "/" << w.bareWall << "\n";
        ASSERT_EQ(w.outer, 170);
        ASSERT_EQ(w.inner, 340);
        ASSERT_EQ(w.wall, 170);
        ASSERT_EQ(w.bareWall, 30);
        expectTabulated(w.outer - w.outerFlagged, w.outer - t.top, "on a wall: top row missed");
        expectTabulated(w.innerFlagged, t.below, "on a wall: rows below flagged");
        expectTabulated(w.wallFlagged, t.wallsUnder, "on a wall: walls under the sheet flagged");
        expectTabulated(w.bareWall - w.bareWallFlagged, w.bareWall - t.bareWalls,
                        "on a wall: bare walls missed");
    }
}

/// The detectors that judge by the arrangement of the neighbours, not their number.
class GeometricDetectors : public SurfaceDetectors
{
};

TEST_P(GeometricDetectors, jitteredSheetsOnlyOuterRowsFlagged)
{
    const auto detector = makeDetector(GetParam());
    for (const int rows : {1, 3, 4, 6})
    {
        SCOPED_TRACE(std::to_string(rows) + " rows");
        if (rows > 1)
        {
            const SheetCounts free = overSeeds(freeSheet, *detector, rows, 0.1);
            EXPECT_EQ(free.outerFlagged, free.outer) << "free sheet";
            EXPECT_EQ(free.innerFlagged, 0) << "free sheet";
        }
        const SheetCounts c = overSeeds(sheetOnWall, *detector, rows, 0.1);
        EXPECT_EQ(c.outerFlagged, c.outer) << "on a wall: the top row";
        EXPECT_EQ(c.innerFlagged, 0) << "on a wall: the rows below it";
        EXPECT_EQ(c.bareWallFlagged, c.bareWall) << "on a wall: walls with no fluid above";
        // arc judges walls by number density (n* < 0.97 n0), which a jittered sheet lowers
        if (GetParam() != "arc")
        {
            EXPECT_EQ(c.wallFlagged, 0) << "on a wall: walls under the sheet";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(ArcTsukamotoMarrone, GeometricDetectors,
                         ::testing::Values("arc", "Tsukamoto2016", "Marrone2010"),
                         [](const auto& info) { return std::string(info.param); });

TEST(Tsukamoto2016, centroidDeviationOfASurfaceRowAndAnInteriorParticle)
{
    // top row of a block: the neighbours below, w = re/r - 1 (re = 2.1): sum_j w_ij y_ij =
    // -(w(1) + 2 w(sqrt2) + 2 w(2)) L0 over sum_j w_ij = 2 w(1) + 2 w(2) + w(1) + 2 w(sqrt2) + w(2)
    const int n = 12;
    ParticleSet p = test::lattice(n, n, L0);
    NeighbourList list;
    CellList(2).build(p, 2.1 * L0, list);
    const scalar w1 = 1.1, w2 = 2.1 / std::sqrt(2.0) - 1, w3 = 0.05;
    const scalar expected = (w1 + 2 * w2 + 2 * w3) / (3 * w1 + 2 * w2 + 3 * w3) * L0;
    EXPECT_NEAR(expected / L0, 0.4909, 1e-4);
    const auto& w = testKernel().weight();
    EXPECT_NEAR(freeSurface::centroidDeviation(p, list, w, 2.1 * L0, (n - 1) * n + n / 2),
                expected, 1e-15);
    EXPECT_NEAR(freeSurface::centroidDeviation(p, list, w, 2.1 * L0, 5 * n + 5), 0, 1e-15);
}

namespace {

/// nx x ny x nz fluid particles at spacing L0, jittered by jitter L0; surface flags.
std::vector<std::uint8_t> detect3(const freeSurface::FreeSurfaceDetector& detector, int nx, int ny,
                                  int nz, scalar jitter)
{
    ParticleSet p;
    std::mt19937 random(7);
    std::uniform_real_distribution<scalar> u(-jitter, jitter);
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                p.add(Vector((i + u(random)) * L0, (j + u(random)) * L0, (k + u(random)) * L0),
                      ParticleType::fluid, 0);
    return detect(detector, p, testKernel3());
}

} // namespace

TEST(ThreeDimensions, slabThreeThickOnlyOuterLayersFlagged)
{
    // a slab 3 particles thick (y), 14 x 14 in x and z; the middle 8 x 8 columns are checked
    const freeSurface::FreeSurfaceTsukamoto2016 tsukamoto(testKernel3(), 0.97, 0.2);
    const freeSurface::FreeSurfaceMarrone2010 marrone(testKernel3(), 0.2, 0.75, 1.05 * L0);
    const int n = 14, rows = 3;
    for (const scalar jitter : {0.0, 0.1})
        for (const freeSurface::FreeSurfaceDetector* detector :
             {static_cast<const freeSurface::FreeSurfaceDetector*>(&tsukamoto),
              static_cast<const freeSurface::FreeSurfaceDetector*>(&marrone)})
        {
            const auto surface = detect3(*detector, n, rows, n, jitter);
            for (int k = 3; k < n - 3; ++k)
                for (int j = 0; j < rows; ++j)
                    for (int i = 3; i < n - 3; ++i)
                        EXPECT_EQ(surface[(k * rows + j) * n + i], j != 1)
                            << detector->name() << " jitter " << jitter << " (" << i << ", " << j
                            << ", " << k << ")";
        }
}

namespace {

/// Every detector that works in 3-D, with its default coefficients and the 3-D kernel.
std::vector<std::unique_ptr<freeSurface::FreeSurfaceDetector>> detectors3()
{
    std::vector<std::unique_ptr<freeSurface::FreeSurfaceDetector>> d;
    d.push_back(std::make_unique<freeSurface::NumberDensitySurface>(0.97, testKernel3().n0()));
    d.push_back(std::make_unique<freeSurface::FreeSurfaceLee2011>(testKernel3(), 0.97, 0.85, 0.0));
    d.push_back(std::make_unique<freeSurface::FreeSurfaceTsukamoto2016>(testKernel3(), 0.97, 0.2));
    d.push_back(std::make_unique<freeSurface::FreeSurfaceMarrone2010>(testKernel3(), 0.2, 0.75,
                                                                      1.05 * L0));
    return d;
}

} // namespace

TEST(ThreeDimensions, blockFacesEdgesAndCornersFlaggedInteriorNot)
{
    // an 8 x 8 x 8 lattice block: 6 x 6 x 6 inner particles, 6 faces of 36, 12 edges of 6,
    // 8 corners
    const int n = 8;
    for (const auto& detector : detectors3())
    {
        const auto surface = detect3(*detector, n, n, n, 0.0);
        int flagged[4] = {0, 0, 0, 0}, total[4] = {0, 0, 0, 0}; // inner, face, edge, corner
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i)
                {
                    const int sides = (i == 0 || i == n - 1) + (j == 0 || j == n - 1) +
                                      (k == 0 || k == n - 1);
                    ++total[sides];
                    flagged[sides] += surface[(k * n + j) * n + i];
                }
        EXPECT_EQ(total[0], 216);
        EXPECT_EQ(total[1], 6 * 36);
        EXPECT_EQ(total[2], 12 * 6);
        EXPECT_EQ(total[3], 8);
        EXPECT_EQ(flagged[0], 0) << detector->name() << ": inner particles flagged";
        EXPECT_EQ(flagged[1], total[1]) << detector->name() << ": faces";
        EXPECT_EQ(flagged[2], total[2]) << detector->name() << ": edges";
        EXPECT_EQ(flagged[3], total[3]) << detector->name() << ": corners";
    }
}

TEST(ThreeDimensions, sheetFourThickOnlyOuterLayersFlagged)
{
    // a sheet 4 particles thick (y), 14 x 14 in x and z, the middle 8 x 8 columns checked: the
    // two outer layers are surface, the two inner layers not. On the lattice every detector;
    // jittered by 0.1 L0 (five seeds) Tsukamoto2016, Marrone2010 and Lee2011, while
    // numberDensity flags every outer particle and 90 of the 640 inner ones (docs/method.md)
    const int n = 14, rows = 4;
    for (const scalar jitter : {0.0, 0.1})
        for (const auto& detector : detectors3())
        {
            int outer = 0, outerFlagged = 0, inner = 0, innerFlagged = 0;
            for (unsigned seed = 1; seed <= (jitter > 0 ? 5u : 1u); ++seed)
            {
                ParticleSet p = test::lattice3(n, rows, n, L0, jitter, seed);
                const auto surface = detect(*detector, p, testKernel3());
                for (int k = 3; k < n - 3; ++k)
                    for (int j = 0; j < rows; ++j)
                        for (int i = 3; i < n - 3; ++i)
                        {
                            const bool isOuter = j == 0 || j == rows - 1;
                            const bool flagged = surface[(k * rows + j) * n + i];
                            (isOuter ? outer : inner) += 1;
                            (isOuter ? outerFlagged : innerFlagged) += flagged;
                        }
            }
            std::cout << "[ numbers  ] 3-D sheet of 4 layers, jitter " << jitter << ", "
                      << detector->name() << ": outer " << outerFlagged << "/" << outer
                      << ", inner " << innerFlagged << "/" << inner << std::endl;
            EXPECT_EQ(outerFlagged, outer) << detector->name() << " jitter " << jitter;
            if (jitter > 0 && detector->name() == "numberDensity")
                expectTabulated(innerFlagged, 90, "numberDensity, jittered: inner flagged");
            else
                EXPECT_EQ(innerFlagged, 0) << detector->name() << " jitter " << jitter;
        }
}

TEST(ThreeDimensions, arcIsAnErrorThatNamesTheDetectorsToUse)
{
    const io::Dictionary dict =
        io::Dictionary::parse("\nmodel arc;\n", "system/mpsSolution", "freeSurface");
    try
    {
        freeSurface::selectFreeSurface(dict, testKernel3());
        FAIL() << "arc accepted in 3-D";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.message(),
                  "the arc method of free-surface detection is 2-D only (dimension 3); in 3-D "
                  "use Tsukamoto2016 (the neighbour centroid deviation, as tutorials/damBreak3D "
                  "does), Marrone2010 or numberDensity");
        EXPECT_EQ(e.line(), 2);
    }
}

TEST(FreeSurfaceSelection, newDetectorsByTheirWordsWithTheirCoefficients)
{
    for (const std::string word : {"Lee2011", "Tsukamoto2016", "Marrone2010"})
    {
        const io::Dictionary dict = io::Dictionary::parse(
            "model " + word + ";", "system/mpsSolution", "freeSurface");
        EXPECT_EQ(freeSurface::selectFreeSurface(dict, testKernel())->name(), word);
    }
    // a centroid deviation threshold above the flat surface row's 0.49 L0 keeps that row inner
    const io::Dictionary loose = io::Dictionary::parse(
        "model Tsukamoto2016; Tsukamoto2016Coeffs { delta 0.5; }", "system/mpsSolution",
        "freeSurface");
    ParticleSet p = test::lattice(12, 12, L0);
    const auto surface = detect(*freeSurface::selectFreeSurface(loose, testKernel()), p);
    EXPECT_FALSE(surface[11 * 12 + 6]);
    EXPECT_TRUE(surface[11 * 12 + 11]); // the corner: 0.86 L0 off its neighbours' centroid
}

TEST(FreeSurfaceSelection, badCoefficientsAreNamed)
{
    const auto message = [](const std::string& text)
    {
        try
        {
            freeSurface::selectFreeSurface(
                io::Dictionary::parse(text, "system/mpsSolution", "freeSurface"), testKernel());
        }
        catch (const std::exception& e)
        {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message("model Tsukamoto2016; Tsukamoto2016Coeffs { delta 0; }")
                  .find("Tsukamoto2016Coeffs delta must be positive"),
              std::string::npos);
    EXPECT_NE(message("model Marrone2010; Marrone2010Coeffs { scanRadius 1.5; }")
                  .find("Marrone2010Coeffs scanRadius must be positive and at most half the "
                        "largest effective radius"),
              std::string::npos);
    EXPECT_NE(message("model Lee2011; Lee2011Coeffs { lowBeta 0.99; }")
                  .find("Lee2011Coeffs lowBeta must lie in [0, beta]"),
              std::string::npos);
}
