#pragma once
// Region type sphere: a ball of centre and radius (OpenFOAM's searchableSphere words), a
// circle in 2-D, as a solid, a container (role wall) or water (role fluid).

#include "generation/GeometryRegion.hpp"

namespace mps::generation {

class SphereGeometry : public Geometry
{
public:
    SphereGeometry(const Vector& centre, scalar radius, int dimension);
    RegionBox bounds() const override;
    bool inside(const Vector& r) const override;
    scalar distanceWithin(const Vector& r, scalar radius) const override;
    scalar volume() const override;
    /// A circle of 256 sides in 2-D, a ball of 32 x 64 facets in 3-D, as drawn.
    bool writeVTK(const std::filesystem::path& file) const override;

private:
    Vector centre_;
    scalar radius_;
    int dimension_;
};

class Sphere : public GeometryRegion
{
public:
    Sphere(const io::Dictionary& dict, const word& name, const RegionSetup& setup);
};

} // namespace mps::generation
