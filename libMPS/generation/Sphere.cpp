#include "generation/Sphere.hpp"

#include "generation/PolygonGeometry.hpp"
#include "generation/SurfaceWriter.hpp"
#include "generation/Transform.hpp"

#include <cmath>
#include <numbers>

namespace mps::generation {

namespace {
const bool added = regionTypes().add<Sphere>("sphere");
}

SphereGeometry::SphereGeometry(const Vector& centre, scalar radius, int dimension)
    : centre_(centre), radius_(radius), dimension_(dimension)
{
    if (dimension_ == 2) centre_.z() = 0;
}

RegionBox SphereGeometry::bounds() const
{
    Vector extent = Vector::Constant(radius_);
    if (dimension_ == 2) extent.z() = 0;
    return {centre_ - extent, centre_ + extent};
}

bool SphereGeometry::inside(const Vector& r) const
{
    return (r - centre_).norm() < radius_;
}

scalar SphereGeometry::distanceWithin(const Vector& r, scalar radius) const
{
    const scalar d = std::abs((r - centre_).norm() - radius_);
    return d < radius ? d : far;
}

scalar SphereGeometry::volume() const
{
    return dimension_ == 2 ? std::numbers::pi * radius_ * radius_
                           : 4.0 / 3.0 * std::numbers::pi * std::pow(radius_, 3);
}

bool SphereGeometry::writeVTK(const std::filesystem::path& file) const
{
    const scalar pi = std::numbers::pi;
    if (dimension_ == 2)
    {
        PolygonGeometry::Polyline circle;
        for (int k = 0; k < 256; ++k)
            circle.points.push_back(centre_ + radius_ * Vector(std::cos(2 * pi * k / 256),
                                                               std::sin(2 * pi * k / 256), 0));
        writeLoops({circle}, file);
        return true;
    }
    // latitude rings 1 .. n-1 of 2n points, and the two poles
    const int n = 32;
    std::vector<Vector> points{centre_ + radius_ * Vector::UnitZ(), centre_ - radius_ * Vector::UnitZ()};
    for (int i = 1; i < n; ++i)
        for (int j = 0; j < 2 * n; ++j)
        {
            const scalar theta = pi * i / n, phi = pi * j / n;
            points.push_back(centre_ + radius_ * Vector(std::sin(theta) * std::cos(phi),
                                                        std::sin(theta) * std::sin(phi), std::cos(theta)));
        }
    auto at = [&](int i, int j) { return 2L + (i - 1) * 2L * n + (j % (2 * n)); };
    std::vector<std::array<long, 3>> triangles;
    for (int j = 0; j < 2 * n; ++j)
    {
        triangles.push_back({0, at(1, j), at(1, j + 1)});
        triangles.push_back({1, at(n - 1, j + 1), at(n - 1, j)});
        for (int i = 1; i + 1 < n; ++i)
        {
            triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
    writeTriangles(points, triangles, file);
    return true;
}

Sphere::Sphere(const io::Dictionary& dict, const word& name, const RegionSetup& setup)
    : GeometryRegion(dict, name, setup, readRole(dict))
{
    auto keywords = GeometryRegion::keywords(role());
    keywords.insert(keywords.end(), {"role", "centre", "radius"});
    dict.checkKeywords(keywords);
    const Transform transform(dict);
    const scalar radius = dict.get<scalar>("radius");
    if (!(radius > 0)) dict.fatal("radius must be positive", dict.entry("radius").line);
    setGeometry(std::make_unique<SphereGeometry>(transform(dict.get<Vector>("centre")),
                                                 transform.length(radius),
                                                 setup.lattice.dimension));
}

} // namespace mps::generation
