#pragma once
// Region types surfaceSolid, surfaceWall and surfaceFluid: a surface file of the case's
// constant/triSurface (file box.stl;) in the role its type names (GeometryRegion.hpp):
//   surfaceSolid  a closed surface filled as a solid (an obstacle, a body);
//   surfaceWall   a container or a bed, closed or open; its fluid side is insidePoint's, else
//                 the inside of a closed surface, the front (the side the normals point to)
//                 of an open one;
//   surfaceFluid  water filling a closed surface, or its part below fillLevel.
// The log reports the surface: triangles, bounding box, closed or not, enclosed volume.
// createParticles writes the surface as drawn (transformed; in 2-D the cut) to
// VTK/surfaces/<region>.vtp, for paraMPS to show beside the particles.

#include "generation/GeometryRegion.hpp"
#include "generation/SurfaceGeometry.hpp"

namespace mps::generation {

class SurfaceRegion : public GeometryRegion
{
public:
    SurfaceRegion(const io::Dictionary& dict, const word& name, const RegionSetup& setup);
    void checkScale(const RegionBox& container) const override;

private:
    std::string file_;  ///< as the log and errors name it: constant/triSurface/<file>
    SurfaceReport report_;
};

} // namespace mps::generation
