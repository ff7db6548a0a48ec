#include "generation/Polygon.hpp"

#include "generation/PolygonGeometry.hpp"
#include "generation/Transform.hpp"

namespace mps::generation {

namespace {
const bool added = regionTypes().add<Polygon>("polygon");
}

Polygon::Polygon(const io::Dictionary& dict, const word& name, const RegionSetup& setup)
    : GeometryRegion(dict, name, setup, readRole(dict))
{
    auto keywords = GeometryRegion::keywords(role());
    keywords.insert(keywords.end(), {"role", "points"});
    dict.checkKeywords(keywords);
    if (setup.lattice.dimension != 2)
        dict.fatal("region " + name + ": a polygon is a 2-D shape; in 3-D give the surface " +
                       "as a file (surfaceSolid, surfaceWall, surfaceFluid)",
                   dict.entry("type").line);
    const Transform transform(dict);
    PolygonGeometry::Polyline loop;
    for (const Vector& p : dict.get<std::vector<Vector>>("points")) loop.points.push_back(transform(p));
    if (loop.points.size() < 3)
        dict.fatal("a polygon needs at least 3 points", dict.entry("points").line);
    setGeometry(std::make_unique<PolygonGeometry>(std::vector<PolygonGeometry::Polyline>{loop}));
}

} // namespace mps::generation
