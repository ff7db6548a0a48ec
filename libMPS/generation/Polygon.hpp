#pragma once
// Region type polygon (2-D): the closed polygon through points ((x y 0) ...), as a solid (a
// wedge, a beach), a container (role wall) or water (role fluid).

#include "generation/GeometryRegion.hpp"

namespace mps::generation {

class Polygon : public GeometryRegion
{
public:
    Polygon(const io::Dictionary& dict, const word& name, const RegionSetup& setup);
};

} // namespace mps::generation
