#include "generation/Sphere.hpp"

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
