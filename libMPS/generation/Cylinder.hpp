#pragma once
// Region type cylinder: in 3-D the cylinder from point1 to point2 of radius radius (OpenFOAM's
// searchableCylinder words); in 2-D a circle of centre and radius (a cylinder across the
// case's plane). As a solid, a container (role wall) or water (role fluid).

#include "generation/GeometryRegion.hpp"

namespace mps::generation {

/// The finite cylinder in 3-D.
class CylinderGeometry : public Geometry
{
public:
    CylinderGeometry(const Vector& point1, const Vector& point2, scalar radius);
    RegionBox bounds() const override;
    bool inside(const Vector& r) const override;
    scalar distanceWithin(const Vector& r, scalar radius) const override;
    scalar volume() const override;
    /// 64 sides and the two end discs, as drawn.
    bool writeVTK(const std::filesystem::path& file) const override;

private:
    Vector point1_, axis_;  ///< axis_: unit, from point1 to point2
    scalar length_, radius_;
};

class Cylinder : public GeometryRegion
{
public:
    Cylinder(const io::Dictionary& dict, const word& name, const RegionSetup& setup);
};

} // namespace mps::generation
