// Regions from surfaces and shapes: an STL box against the same solidBox, the volume of
// spheres and cylinders on the lattice, transforms, the 2-D cut of a 3-D surface, containers
// and beds given as surfaces, the surfaces written as drawn, and each bad input's message.

#include "core/Error.hpp"
#include "generation/ParticleGenerator.hpp"
#include "generation/Transform.hpp"
#include "io/Dictionary.hpp"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <tuple>

using namespace mps;
namespace fs = std::filesystem;

namespace {

/// A case directory for surface files: MPS_TEST_TMP/geometry/<name>.
fs::path caseDir(const std::string& name)
{
    const fs::path dir = fs::path(MPS_TEST_TMP) / "geometry" / name;
    fs::remove_all(dir);
    fs::create_directories(dir / "constant" / "triSurface");
    fs::create_directories(dir / "system");
    return dir;
}

struct Generated
{
    ParticleSet particles;
    std::string log;
};

Generated generate(const fs::path& dir, const std::string& text, scalar L0, int dimension,
                   const fs::path& surfaceDirectory = {})
{
    const io::Dictionary d = io::Dictionary::parse(text, (dir / "system" / "createParticlesDict").string(),
                                                   "system/createParticlesDict");
    std::ostringstream log;
    const Vector g = dimension == 2 ? Vector(0, -9.81, 0) : Vector(0, 0, -9.81);
    Generated out{generation::generateParticles(d, L0, dimension, 1000, g, log, surfaceDirectory), ""};
    out.log = log.str();
    return out;
}

/// The message and line of the FatalIOError that generating text throws ("" if none).
std::pair<std::string, int> errorOf(const fs::path& dir, const std::string& text, scalar L0,
                                    int dimension)
{
    try
    {
        generate(dir, text, L0, dimension);
    }
    catch (const FatalIOError& e)
    {
        return {e.message(), e.line()};
    }
    return {"", 0};
}

using Triangle = std::array<Vector, 3>;

void writeStl(const fs::path& file, const std::vector<Triangle>& triangles, bool binary)
{
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    for (const Triangle& t : triangles)
    {
        vtkIdType ids[3];
        for (int v = 0; v < 3; ++v) ids[v] = points->InsertNextPoint(t[v].x(), t[v].y(), t[v].z());
        cells->InsertNextCell(3, ids);
    }
    auto surface = vtkSmartPointer<vtkPolyData>::New();
    surface->SetPoints(points);
    surface->SetPolys(cells);
    auto writer = vtkSmartPointer<vtkSTLWriter>::New();
    writer->SetInputData(surface);
    writer->SetFileName(file.c_str());
    if (binary)
        writer->SetFileTypeToBinary();
    else
        writer->SetFileTypeToASCII();
    writer->Write();
}

/// The 12 triangles of the box [a, b], facing out.
std::vector<Triangle> box(const Vector& a, const Vector& b)
{
    auto corner = [&](int i, int j, int k) {
        return Vector(i ? b.x() : a.x(), j ? b.y() : a.y(), k ? b.z() : a.z());
    };
    std::vector<Triangle> t;
    auto quad = [&](const Vector& p, const Vector& q, const Vector& r, const Vector& s) {
        t.push_back({p, q, r});
        t.push_back({p, r, s});
    };
    quad(corner(0, 0, 0), corner(0, 1, 0), corner(1, 1, 0), corner(1, 0, 0));  // z = a
    quad(corner(0, 0, 1), corner(1, 0, 1), corner(1, 1, 1), corner(0, 1, 1));  // z = b
    quad(corner(0, 0, 0), corner(1, 0, 0), corner(1, 0, 1), corner(0, 0, 1));  // y = a
    quad(corner(0, 1, 0), corner(0, 1, 1), corner(1, 1, 1), corner(1, 1, 0));  // y = b
    quad(corner(0, 0, 0), corner(0, 0, 1), corner(0, 1, 1), corner(0, 1, 0));  // x = a
    quad(corner(1, 0, 0), corner(1, 1, 0), corner(1, 1, 1), corner(1, 0, 1));  // x = b
    return t;
}

/// Positions and types, in order, exactly.
void expectSameParticles(const ParticleSet& a, const ParticleSet& b)
{
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        EXPECT_EQ(a.position[i], b.position[i]) << i;
        EXPECT_EQ(a.type[i], b.type[i]) << i;
    }
}

using Site = std::tuple<long, long, long, int>;
/// Positions on the lattice of origin 0 as integer sites, with the type: order-free comparison.
std::set<Site> sites(const ParticleSet& p, scalar L0)
{
    std::set<Site> s;
    for (std::size_t i = 0; i < p.size(); ++i)
        s.insert({std::lround(p.position[i].x() / L0 - 0.5), std::lround(p.position[i].y() / L0 - 0.5),
                  std::lround(p.position[i].z() / L0 - 0.5), static_cast<int>(p.type[i])});
    return s;
}

const std::string water2D = "water { type fluidBox; min (0 0 0); max (0.1 0.1 0); }\n";
const std::string water3D = "water { type fluidBox; min (0 0 0); max (0.1 0.1 0.1); }\n";

} // namespace

TEST(SurfaceRegion, anStlBoxGivesExactlyTheParticlesOfTheSameSolidBox)
{
    // off the origin, on the lattice of origin (0.0025 0 0): the damBreak3D tutorial's
    const fs::path dir = caseDir("stlBox");
    const Vector a(0.0025 + 24 * 0.0275, 11 * 0.0275, 0), b = a + Vector(6, 15, 6) * 0.0275;
    for (bool binary : {false, true})
    {
        writeStl(dir / "constant" / "triSurface" / "box.stl", box(a, b), binary);
        std::ostringstream solidBox;
        solidBox.precision(17);
        const std::string water = "water { type fluidBox; min (0.0025 0 0); max (0.1125 0.11 0.11); }\n";
        solidBox << "latticeOrigin (0.0025 0 0); regions { " << water
                 << "box { type solidBox; min (" << a.transpose() << "); max (" << b.transpose()
                 << "); wallLayers 1; } }";
        const std::string surface = "latticeOrigin (0.0025 0 0); regions { " + water +
                                    "box { type surfaceSolid; file box.stl; wallLayers 1; } }";
        const Generated fromBox = generate(dir, solidBox.str(), 0.0275, 3);
        const Generated fromStl = generate(dir, surface, 0.0275, 3);
        EXPECT_EQ(fromBox.particles.count(ParticleType::wall), 6 * 15 * 6 - 4 * 13 * 4);
        expectSameParticles(fromBox.particles, fromStl.particles);
        EXPECT_NE(fromStl.log.find("surface constant/triSurface/box.stl (region box): 12 triangles"),
                  std::string::npos)
            << fromStl.log;
        EXPECT_NE(fromStl.log.find("closed, volume 0.01123"), std::string::npos) << fromStl.log;
    }
}

TEST(SurfaceRegion, anObjBoxGivesTheSameParticlesAsTheStlOne)
{
    const fs::path dir = caseDir("objBox");
    std::ofstream obj(dir / "constant" / "triSurface" / "box.obj");
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) obj << "v " << 0.1 + 0.3 * i << " " << 0.1 + 0.2 * j << " " << 0.2 * k << "\n";
    // vertex (i, j, k) is 1 + i + 2 j + 4 k; quads facing out
    obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    obj.close();
    const auto fromObj = generate(dir, "regions { " + water3D + "b { type surfaceSolid; file box.obj; } }", 0.05, 3);
    const auto fromBox = generate(dir, "regions { " + water3D +
                                           "b { type solidBox; min (0.1 0.1 0); max (0.4 0.3 0.2); } }",
                                  0.05, 3);
    expectSameParticles(fromBox.particles, fromObj.particles);
}

TEST(SurfaceRegion, theTwoDimensionalCutOfAThreeDimensionalBoxIsTheTwoDimensionalBox)
{
    const fs::path dir = caseDir("cut");
    writeStl(dir / "constant" / "triSurface" / "block.stl",
             box(Vector(0.2, 0, -0.5), Vector(0.5, 0.3, 0.5)), true);
    const auto cut = generate(dir, "regions { " + water2D +
                                       "block { type surfaceSolid; file block.stl; wallLayers 2; } }",
                              0.02, 2);
    const auto square = generate(dir, "regions { " + water2D +
                                          "block { type solidBox; min (0.2 0 0); max (0.5 0.3 0); "
                                          "wallLayers 2; } }",
                                 0.02, 2);
    EXPECT_EQ(square.particles.count(ParticleType::dummy), 11 * 11);
    expectSameParticles(square.particles, cut.particles);
    EXPECT_NE(cut.log.find("cut by the plane z = 0: bounding box (0.2 0) (0.5 0.3), area 0.09 m^2"),
              std::string::npos)
        << cut.log;
}

namespace {

/// The triangles of the L-shaped prism: the polygon (0 0) (0.4 0) (0.4 0.1) (0.1 0.1) (0.1 0.3)
/// (0 0.3) (area 0.06 m^2, concave at (0.1 0.1)) from z = -0.5 to 0.5, facing out; each cap a
/// fan from the concave corner, which sees the whole polygon.
std::vector<Triangle> lPrism()
{
    const std::vector<Vector> profile{{0, 0, 0}, {0.4, 0, 0}, {0.4, 0.1, 0},
                                      {0.1, 0.1, 0}, {0.1, 0.3, 0}, {0, 0.3, 0}};
    const Vector low(0, 0, -0.5), high(0, 0, 0.5);
    std::vector<Triangle> t;
    for (std::size_t k = 0; k < profile.size(); ++k)
    {
        const Vector& a = profile[k];
        const Vector& b = profile[(k + 1) % profile.size()];
        t.push_back({a + low, b + low, b + high});
        t.push_back({a + low, b + high, a + high});
    }
    for (std::size_t k = 4; k < 3 + profile.size(); ++k)
    {
        const Vector& corner = profile[3];
        const Vector& a = profile[k % profile.size()];
        const Vector& b = profile[(k + 1) % profile.size()];
        t.push_back({corner + low, b + low, a + low});
        t.push_back({corner + high, a + high, b + high});
    }
    return t;
}

struct WrittenSurface
{
    vtkSmartPointer<vtkPolyData> data;
    scalar triangleArea = 0;  ///< of its polygons
    std::vector<Vector> centroids;  ///< of its polygons
};

WrittenSurface readVtp(const fs::path& file)
{
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    WrittenSurface out;
    out.data = reader->GetOutput();
    vtkCellArray* polys = out.data->GetPolys();
    auto ids = vtkSmartPointer<vtkIdList>::New();
    polys->InitTraversal();
    while (polys->GetNextCell(ids))
    {
        EXPECT_EQ(ids->GetNumberOfIds(), 3);
        double p[3][3];
        for (int v = 0; v < 3; ++v) out.data->GetPoint(ids->GetId(v), p[v]);
        const Vector a(p[0][0], p[0][1], p[0][2]), b(p[1][0], p[1][1], p[1][2]),
            c(p[2][0], p[2][1], p[2][2]);
        out.triangleArea += 0.5 * (b - a).cross(c - a).norm();
        out.centroids.push_back((a + b + c) / 3);
    }
    return out;
}

} // namespace

TEST(SurfaceRegion, eachSurfaceIsWrittenAsDrawnTransformedAndIn2DCut)
{
    const fs::path dir = caseDir("written");
    const fs::path surfaces = dir / "VTK" / "surfaces";
    writeStl(dir / "constant" / "triSurface" / "l.stl", lPrism(), false);
    const std::string regions =
        "regions { " + water2D +
        "l { type surfaceSolid; file l.stl; transform { translate (0.3 0.1 0); } } }";
    // a surface of an earlier run, of a region since removed: not left beside the new ones
    fs::create_directories(surfaces);
    std::ofstream(surfaces / "old.vtp") << "stale";

    // 2-D: the cut, an L moved by (0.3 0.1), as one closed line of its 6 corners and filled
    // with triangles that cover the L (0.06 m^2) and lie inside it, concave corner and all
    const auto twoD = generate(dir, regions, 0.02, 2, surfaces);
    EXPECT_FALSE(fs::exists(surfaces / "old.vtp"));
    ASSERT_TRUE(fs::exists(surfaces / "l.vtp"));
    EXPECT_NE(twoD.log.find("Wrote the surface of region l as drawn: " + (surfaces / "l.vtp").string()),
              std::string::npos)
        << twoD.log;
    const WrittenSurface cut = readVtp(surfaces / "l.vtp");
    ASSERT_EQ(cut.data->GetNumberOfLines(), 1);
    auto ids = vtkSmartPointer<vtkIdList>::New();
    cut.data->GetLines()->InitTraversal();
    cut.data->GetLines()->GetNextCell(ids);
    ASSERT_GE(ids->GetNumberOfIds(), 7);  // the corners, perhaps points on the edges, closed
    EXPECT_EQ(ids->GetId(0), ids->GetId(ids->GetNumberOfIds() - 1));
    double bounds[6];
    cut.data->GetBounds(bounds);
    EXPECT_NEAR(bounds[0], 0.3, 1e-6);
    EXPECT_NEAR(bounds[1], 0.7, 1e-6);
    EXPECT_NEAR(bounds[2], 0.1, 1e-6);
    EXPECT_NEAR(bounds[3], 0.4, 1e-6);
    EXPECT_EQ(bounds[4], 0.0);
    EXPECT_EQ(bounds[5], 0.0);
    EXPECT_NEAR(cut.triangleArea, 0.06, 1e-6);
    for (const Vector& c : cut.centroids)
    {
        const Vector q = c - Vector(0.3, 0.1, 0);
        EXPECT_TRUE(q.y() < 0.1 || q.x() < 0.1) << "a triangle outside the L at " << c.transpose();
    }

    // 3-D: the triangles moved, all of them (20)
    const auto threeD = generate(dir, "regions { " + water3D +
                                          "l { type surfaceSolid; file l.stl; transform { translate (0.3 0.1 0.6); } } }",
                                 0.05, 3, surfaces);
    const WrittenSurface prism = readVtp(surfaces / "l.vtp");
    EXPECT_EQ(prism.data->GetNumberOfPolys(), 20);
    prism.data->GetBounds(bounds);
    EXPECT_NEAR(bounds[0], 0.3, 1e-6);
    EXPECT_NEAR(bounds[3], 0.4, 1e-6);
    EXPECT_NEAR(bounds[4], 0.1, 1e-6);
    EXPECT_NEAR(bounds[5], 1.1, 1e-6);

    // no directory given (every other test here), none written; no surface region, none left
    const fs::path plain = caseDir("notWritten");
    generate(plain, "regions { " + water2D + "b { type solidBox; min (0.2 0 0); max (0.3 0.1 0); } }",
             0.02, 2);
    EXPECT_FALSE(fs::exists(plain / "VTK"));
    generate(dir, "regions { " + water2D + "b { type solidBox; min (0.2 0 0); max (0.3 0.1 0); } }",
             0.02, 2, surfaces);
    EXPECT_FALSE(fs::exists(surfaces / "l.vtp"));
}

TEST(ShapeRegion, shapesAreWrittenAsDrawnToo)
{
    // a circle, a polygon (2-D), a sphere and a cylinder (3-D): their outline's or facets'
    // bounds those of the shape (to VTK's single-precision points), a filled circle's area
    // within 0.1 % of pi r^2
    const fs::path dir = caseDir("shapesWritten");
    const fs::path surfaces = dir / "VTK" / "surfaces";
    generate(dir, "regions { " + water2D +
                      "pier { type cylinder; role solid; centre (0.5 0.2 0); radius 0.1; }"
                      " wedge { type polygon; role solid; points ((0.7 0 0) (0.9 0 0) (0.9 0.1 0)); } }",
             0.02, 2, surfaces);
    const WrittenSurface circle = readVtp(surfaces / "pier.vtp");
    double b[6];
    circle.data->GetBounds(b);
    EXPECT_NEAR(b[0], 0.4, 1e-6);
    EXPECT_NEAR(b[1], 0.6, 1e-6);
    EXPECT_NEAR(b[3], 0.3, 1e-4);
    EXPECT_NEAR(circle.triangleArea / (std::numbers::pi * 0.01), 1, 1e-3);
    const WrittenSurface wedge = readVtp(surfaces / "wedge.vtp");
    EXPECT_NEAR(wedge.triangleArea, 0.01, 1e-8);
    generate(dir, "regions { " + water3D +
                      "ball { type sphere; role solid; centre (0.5 0.5 0.5); radius 0.2; }"
                      " post { type cylinder; role solid; point1 (0.2 0.2 0); point2 (0.2 0.2 0.4); radius 0.05; } }",
             0.05, 3, surfaces);
    const WrittenSurface ball = readVtp(surfaces / "ball.vtp");
    ball.data->GetBounds(b);
    EXPECT_NEAR(b[4], 0.3, 1e-6);
    EXPECT_NEAR(b[5], 0.7, 1e-6);
    EXPECT_NEAR(ball.triangleArea / (4 * std::numbers::pi * 0.04), 1, 0.01);
    const WrittenSurface post = readVtp(surfaces / "post.vtp");
    post.data->GetBounds(b);
    EXPECT_NEAR(b[4], 0, 1e-6);
    EXPECT_NEAR(b[5], 0.4, 1e-6);
    const scalar postArea = 2 * std::numbers::pi * 0.05 * 0.4 + 2 * std::numbers::pi * 0.0025;
    EXPECT_NEAR(post.triangleArea / postArea, 1, 0.01);
}

TEST(ShapeRegion, aSphereAndACylinderHoldTheirVolumeWithinOnePercentAtDOverForty)
{
    const fs::path dir = caseDir("shapes");
    const scalar D = 0.4, L0 = D / 40;
    struct Shape
    {
        std::string region;
        int dimension;
        scalar volume;
    };
    const std::vector<Shape> shapes{
        {"s { type sphere; role solid; centre (0.5 0.5 0.5); radius 0.2; }", 3,
         4.0 / 3 * std::numbers::pi * 0.008},
        {"c { type cylinder; role solid; point1 (0.5 0.5 0.1); point2 (0.5 0.5 0.5); radius 0.2; }", 3,
         std::numbers::pi * 0.04 * 0.4},
        {"c { type cylinder; role solid; centre (0.5 0.5 0); radius 0.2; }", 2, std::numbers::pi * 0.04},
    };
    for (const Shape& shape : shapes)
    {
        const auto p = generate(dir, "regions { " + std::string(shape.dimension == 3 ? water3D : water2D) +
                                         shape.region + " }",
                                L0, shape.dimension);
        const scalar sites = static_cast<scalar>(p.particles.size() - p.particles.count(ParticleType::fluid));
        const scalar volume = sites * std::pow(L0, shape.dimension);
        EXPECT_NEAR(volume / shape.volume, 1.0, 0.01) << shape.region;
        // wall particles: within L0 of the surface, one layer: the surface's area in L0^(d-1)
        EXPECT_GT(p.particles.count(ParticleType::wall), 0) << shape.region;
    }
}

TEST(Transform, scaleThenRotateThenTranslate)
{
    const io::Dictionary d = io::Dictionary::parse(
        "transform { scale 2; rotate ((0 0 1) 90); translate (1 0 0); }", "f", "f");
    const generation::Transform t(d);
    const Vector x = t(Vector(1, 0.5, 3));
    // scaled (2 1 6), rotated a quarter turn about z (-1 2 6), moved (0 2 6)
    EXPECT_NEAR(x.x(), 0, 1e-15);
    EXPECT_NEAR(x.y(), 2, 1e-15);
    EXPECT_NEAR(x.z(), 6, 1e-15);
    EXPECT_TRUE(t.rotates());
}

TEST(ShapeRegion, aTransformedPolygonLandsOnTheHandComputedSites)
{
    // the unit square scaled by 0.2, turned a quarter about z, moved by (0.4 0.1): it covers
    // x in [0.2, 0.4], y in [0.1, 0.3], the solidBox there
    const fs::path dir = caseDir("polygon");
    const auto moved = generate(dir, "regions { " + water2D +
                                         "p { type polygon; role solid; points ((0 0 0) (1 0 0) (1 1 0) (0 1 0));"
                                         " transform { scale 0.2; rotate ((0 0 1) 90); translate (0.4 0.1 0); } } }",
                                0.02, 2);
    const auto square = generate(dir, "regions { " + water2D +
                                          "p { type solidBox; min (0.2 0.1 0); max (0.4 0.3 0); } }",
                                 0.02, 2);
    EXPECT_EQ(sites(moved.particles, 0.02), sites(square.particles, 0.02));
    // a box moved by its transform
    const auto box = generate(dir, "regions { " + water2D +
                                       "p { type solidBox; min (0 0 0); max (0.2 0.2 0);"
                                       " transform { translate (0.2 0.1 0); } } }",
                              0.02, 2);
    EXPECT_EQ(sites(box.particles, 0.02), sites(square.particles, 0.02));
}

TEST(SurfaceRegion, aClosedBoxAsAContainerHasTheTankWallsAndRoundedOuterCorners)
{
    // surfaceWall keeps the sites within (wall + dummy) L0 of the surface: the tank's, less the
    // outermost corner site of each corner (sqrt(2) 2.5 L0 = 3.54 L0 from the corner)
    const fs::path dir = caseDir("container");
    writeStl(dir / "constant" / "triSurface" / "tank.stl", box(Vector(0, 0, -1), Vector(0.4, 0.3, 1)), false);
    const auto surface = generate(dir, "regions { water { type fluidBox; min (0 0 0); max (0.4 0.2 0); }"
                                       " tank { type surfaceWall; file tank.stl; } }",
                                  0.1, 2);
    const auto tank = generate(dir, "regions { water { type fluidBox; min (0 0 0); max (0.4 0.2 0); }"
                                    " tank { type tank; min (0 0 0); max (0.4 0.3 0); } }",
                               0.1, 2);
    EXPECT_EQ(surface.particles.count(ParticleType::wall), tank.particles.count(ParticleType::wall));
    EXPECT_EQ(surface.particles.count(ParticleType::dummy), tank.particles.count(ParticleType::dummy) - 4);
    EXPECT_EQ(surface.particles.count(ParticleType::fluid), 8);
}

TEST(SurfaceRegion, anOpenSlopeIsABedWithItsLayersBehindIt)
{
    // a sheet y = 0.1 + 0.25 x (normals up) across the plane: the bed is the sites below it
    // within 3 L0, the wall the sites within L0
    const fs::path dir = caseDir("slope");
    const Vector a(-0.1, 0.075, -1), b(0.9, 0.325, -1), c(0.9, 0.325, 1), d(-0.1, 0.075, 1);
    writeStl(dir / "constant" / "triSurface" / "slope.stl", {{a, c, b}, {a, d, c}}, false);
    const auto p = generate(dir, "regions { water { type fluidBox; min (0 0.3 0); max (0.8 0.4 0); }"
                                 " bed { type surfaceWall; file slope.stl; wallLayers 1; dummyLayers 2; } }",
                            0.02, 2);
    ASSERT_GT(p.particles.count(ParticleType::wall), 0);
    const scalar cosine = 1 / std::sqrt(1 + 0.25 * 0.25);
    for (std::size_t i = 0; i < p.particles.size(); ++i)
    {
        if (p.particles.isFluid(i)) continue;
        const Vector& r = p.particles.position[i];
        if (r.x() < 0 || r.x() > 0.8) continue;  // the sheet's ends: nearest to its edge
        const scalar depth = (0.1 + 0.25 * r.x() - r.y()) * cosine;  // below the sheet
        EXPECT_GT(depth, 0) << r.transpose();
        EXPECT_LT(depth, 3 * 0.02) << r.transpose();
        EXPECT_EQ(p.particles.type[i] == ParticleType::wall, depth < 0.02) << r.transpose();
    }
    // insidePoint below the sheet turns the bed over
    const auto over = generate(dir, "regions { water { type fluidBox; min (0 0 0); max (0.8 0.05 0); }"
                                    " bed { type surfaceWall; file slope.stl; insidePoint (0.4 0 0); } }",
                               0.02, 2);
    for (std::size_t i = 0; i < over.particles.size(); ++i)
        if (!over.particles.isFluid(i))
        {
            const Vector& r = over.particles.position[i];
            EXPECT_GT(r.y(), 0.1 + 0.25 * r.x()) << r.transpose();
        }
}

TEST(SurfaceRegion, aFillLevelFillsTheContainerAroundASolidWithHydrostaticPressure)
{
    const fs::path dir = caseDir("fill");
    writeStl(dir / "constant" / "triSurface" / "tank.stl", box(Vector(0, 0, -1), Vector(1, 0.5, 1)), true);
    const auto p = generate(dir, "regions { tank { type surfaceWall; file tank.stl; }"
                                 " pier { type cylinder; role solid; centre (0.5 0.1 0); radius 0.1; }"
                                 " water { type surfaceFluid; file tank.stl; fillLevel 0.3; hydrostaticPressure yes; } }",
                            0.02, 2);
    // 50 x 15 sites below 0.3 m, less the pier's (a circle of radius 5 L0: 80 sites)
    const label pier = p.particles.count(ParticleType::wall) + p.particles.count(ParticleType::dummy);
    EXPECT_EQ(p.particles.count(ParticleType::fluid), 50 * 15 - 80);
    EXPECT_GT(pier, 0);
    for (std::size_t i = 0; i < p.particles.size(); ++i)
        if (p.particles.isFluid(i))
        {
            EXPECT_NEAR(p.particles.pressure[i], 1000 * 9.81 * (0.3 - p.particles.position[i].y()), 1e-9);
        }
}

TEST(GeometryBadInput, eachHasOneClearMessageWithItsLine)
{
    const fs::path dir = caseDir("bad");
    const fs::path surfaces = dir / "constant" / "triSurface";
    std::ofstream(surfaces / "garbage.stl") << "this is not a surface\n";
    std::ofstream(surfaces / "part.iges") << "an IGES file\n";
    auto open = box(Vector(0.1, 0.1, 0.1), Vector(0.2, 0.2, 0.2));
    open.pop_back();  // one triangle of the face x = 0.2 missing
    writeStl(surfaces / "open.stl", open, false);
    writeStl(surfaces / "mm.stl", box(Vector(100, 100, 100), Vector(200, 200, 200)), true);
    writeStl(surfaces / "small.stl", box(Vector(0.21, 0.21, 0.21), Vector(0.215, 0.215, 0.215)), true);
    const std::string tank = "tank { type tank; min (0 0 0); max (0.4 0.4 0.4); }\n";
    struct Case
    {
        std::string region, message;
        int line;
    };
    const std::vector<Case> cases{
        {"b { type surfaceSolid;\n file missing.stl; }",
         "cannot read surface file constant/triSurface/missing.stl of region b: no such file", 5},
        {"b { type surfaceSolid;\n file garbage.stl; }",
         "cannot read surface file constant/triSurface/garbage.stl of region b: it holds no "
         "triangle (not a stl surface?)",
         5},
        {"b { type surfaceSolid;\n file part.iges; }",
         "cannot read surface file constant/triSurface/part.iges of region b: its extension is "
         "not one of .stl, .obj, .vtp, .vtk",
         5},
        {"b { type surfaceFluid;\n file open.stl; }",
         "surface constant/triSurface/open.stl of region b is not closed: 3 open edge(s), the "
         "first from (0.2 0.1 0.2) to (0.2 0.2 0.2); a surfaceFluid needs a closed surface",
         5},
        {"b { type surfaceSolid;\n file mm.stl; }",
         "surface constant/triSurface/mm.stl of region b spans 100 m, 250 times the container "
         "(0.4 m): is it in millimetres? (transform { scale 0.001; })",
         5},
        {"b {\n type surfaceSolid; file small.stl; }",
         "region b makes no particle: no lattice site (L0 = 0.050000 m) lies inside it; is it "
         "smaller than L0, or outside the plane z = 0 of a 2-D case?",
         5},
        {"b {\n type sphere; role fluid; centre (0.1 0.1 0.1); radius 0.08; }\n"
         "s { type solidBox; min (0 0 0); max (0.1 0.1 0.1); }",
         "fluid region b overlaps solid s: 1 of its particles lie in the solid, the first at "
         "(0.075 0.075 0.075) (to fill around solids, use a fluidBox or a surfaceFluid with a "
         "fillLevel)",
         5},
        {"b { type solidBox; min (0 0 0); max (0.1 0.1 0.1);\n transform { rotate ((0 0 1) 45); } }",
         "region b: a box cannot be rotated (use a polygon, or a surface file of type "
         "surfaceSolid, surfaceWall or surfaceFluid)",
         5},
    };
    for (const Case& c : cases)
    {
        const auto [message, line] = errorOf(dir, "regions {\n" + tank + water3D + c.region + "\n}\n", 0.05, 3);
        EXPECT_EQ(message, c.message) << c.region;
        EXPECT_EQ(line, c.line) << c.region;
    }
    // 2-D: a surface the case's plane does not cut, and a polygon in 3-D
    writeStl(surfaces / "above.stl", box(Vector(0.1, 0.1, 0.5), Vector(0.2, 0.2, 0.6)), true);
    EXPECT_EQ(errorOf(dir, "regions {\n water { type fluidBox; min (0 0 0); max (0.1 0.1 0); }\n"
                           " b { type surfaceSolid;\n file above.stl; }\n}\n",
                      0.05, 2),
              std::make_pair(std::string("surface constant/triSurface/above.stl of region b: the plane z = 0 "
                                         "of the 2-D case does not cut it (its z from 0.5 to 0.6 m)"),
                             4));
    EXPECT_EQ(errorOf(dir, "regions {\n" + water3D + " b {\n type polygon; role solid; points ((0 0 0) (1 0 0) (1 1 0)); }\n}\n",
                      0.05, 3),
              std::make_pair(std::string("region b: a polygon is a 2-D shape; in 3-D give the surface as a "
                                         "file (surfaceSolid, surfaceWall, surfaceFluid)"),
                             4));
}
