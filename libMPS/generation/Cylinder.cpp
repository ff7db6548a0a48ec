#include "generation/Cylinder.hpp"

#include "generation/Sphere.hpp"
#include "generation/SurfaceWriter.hpp"
#include "generation/Transform.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mps::generation {

namespace {
const bool added = regionTypes().add<Cylinder>("cylinder");
}

CylinderGeometry::CylinderGeometry(const Vector& point1, const Vector& point2, scalar radius)
    : point1_(point1), axis_((point2 - point1).normalized()), length_((point2 - point1).norm()),
      radius_(radius)
{
}

RegionBox CylinderGeometry::bounds() const
{
    // each end disc reaches radius * sqrt(1 - axis_d^2) from its centre along d
    const Vector point2 = point1_ + length_ * axis_;
    Vector reach;
    for (int d = 0; d < 3; ++d) reach[d] = radius_ * std::sqrt(std::max(0.0, 1 - axis_[d] * axis_[d]));
    return {point1_.cwiseMin(point2) - reach, point1_.cwiseMax(point2) + reach};
}

bool CylinderGeometry::inside(const Vector& r) const
{
    const scalar t = (r - point1_).dot(axis_);
    return t > 0 && t < length_ && (r - point1_ - t * axis_).norm() < radius_;
}

scalar CylinderGeometry::distanceWithin(const Vector& r, scalar radius) const
{
    const scalar t = (r - point1_).dot(axis_);
    const scalar rho = (r - point1_ - t * axis_).norm();
    const scalar axial = t < 0 ? -t : t > length_ ? t - length_ : 0.0;  // beyond an end
    const scalar radial = std::max(0.0, rho - radius_);                   // beyond the side
    scalar d;
    if (axial == 0 && radial == 0)
        d = std::min({radius_ - rho, t, length_ - t});  // inside: the nearest of side and ends
    else
        d = std::hypot(axial, radial);
    return d < radius ? d : far;
}

scalar CylinderGeometry::volume() const
{
    return std::numbers::pi * radius_ * radius_ * length_;
}

bool CylinderGeometry::writeVTK(const std::filesystem::path& file) const
{
    // two unit vectors across the axis
    const Vector a = (std::abs(axis_.x()) < 0.9 ? Vector::UnitX() : Vector::UnitY()).cross(axis_).normalized();
    const Vector b = axis_.cross(a);
    const int n = 64;
    const Vector point2 = point1_ + length_ * axis_;
    std::vector<Vector> points{point1_, point2};
    for (int k = 0; k < n; ++k)
    {
        const scalar phi = 2 * std::numbers::pi * k / n;
        const Vector rim = radius_ * (std::cos(phi) * a + std::sin(phi) * b);
        points.push_back(point1_ + rim);
        points.push_back(point2 + rim);
    }
    std::vector<std::array<long, 3>> triangles;
    for (long k = 0; k < n; ++k)
    {
        const long lo = 2 + 2 * k, hi = lo + 1, nextLo = 2 + 2 * ((k + 1) % n), nextHi = nextLo + 1;
        triangles.push_back({lo, nextLo, nextHi});
        triangles.push_back({lo, nextHi, hi});
        triangles.push_back({0, nextLo, lo});
        triangles.push_back({1, hi, nextHi});
    }
    writeTriangles(points, triangles, file);
    return true;
}

Cylinder::Cylinder(const io::Dictionary& dict, const word& name, const RegionSetup& setup)
    : GeometryRegion(dict, name, setup, readRole(dict))
{
    const bool circle = setup.lattice.dimension == 2;
    auto keywords = GeometryRegion::keywords(role());
    keywords.insert(keywords.end(), {"role", "radius"});
    const std::vector<word> placement =
        circle ? std::vector<word>{"centre"} : std::vector<word>{"point1", "point2"};
    keywords.insert(keywords.end(), placement.begin(), placement.end());
    dict.checkKeywords(keywords);
    const Transform transform(dict);
    const scalar radius = dict.get<scalar>("radius");
    if (!(radius > 0)) dict.fatal("radius must be positive", dict.entry("radius").line);
    if (circle)
    {
        setGeometry(std::make_unique<SphereGeometry>(transform(dict.get<Vector>("centre")),
                                                     transform.length(radius), 2));
        return;
    }
    const Vector point1 = transform(dict.get<Vector>("point1"));
    const Vector point2 = transform(dict.get<Vector>("point2"));
    if ((point2 - point1).norm() == 0)
        dict.fatal("a cylinder needs point2 apart from point1", dict.entry("point2").line);
    setGeometry(std::make_unique<CylinderGeometry>(point1, point2, transform.length(radius)));
}

} // namespace mps::generation
