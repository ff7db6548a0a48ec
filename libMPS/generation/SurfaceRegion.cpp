#include "generation/SurfaceRegion.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <filesystem>
#include <ostream>
#include <sstream>

namespace mps::generation {

namespace {
const bool solid = regionTypes().add<SurfaceRegion>("surfaceSolid");
const bool wall = regionTypes().add<SurfaceRegion>("surfaceWall");
const bool fluid = regionTypes().add<SurfaceRegion>("surfaceFluid");

Role roleOf(const io::Dictionary& dict)
{
    const word type = dict.get<word>("type");
    return type == "surfaceSolid" ? Role::solid : type == "surfaceWall" ? Role::wall : Role::fluid;
}

scalar largestSide(const RegionBox& box, int dimension)
{
    scalar side = 0;
    for (int d = 0; d < dimension; ++d) side = std::max(side, box.max[d] - box.min[d]);
    return side;
}
} // namespace

SurfaceRegion::SurfaceRegion(const io::Dictionary& dict, const word& name, const RegionSetup& setup)
    : GeometryRegion(dict, name, setup, roleOf(dict))
{
    auto keywords = GeometryRegion::keywords(role());
    keywords.push_back("file");
    dict.checkKeywords(keywords);
    const int fileLine = dict.entry("file").line;
    file_ = "constant/triSurface/" + dict.get<word>("file");
    const int dimension = setup.lattice.dimension;
    std::string what;
    auto geometry = readSurface(setup.caseDir / file_, Transform(dict), dimension, report_, what);
    if (report_.triangles == 0)
        dict.fatal("cannot read surface file " + file_ + " of region " + name + ": " + what, fileLine);
    if (!report_.closed && role() != Role::wall)
        dict.fatal("surface " + file_ + " of region " + name + " is not closed: " +
                       std::to_string(report_.openEdges) + " open edge(s), the first from " +
                       formatPoint(report_.openEdgeFrom, 3) + " to " + formatPoint(report_.openEdgeTo, 3) +
                       "; a " + dict.get<word>("type") + " needs a closed surface",
                   fileLine);
    if (setup.log)
    {
        std::ostream& log = *setup.log;
        log << "    surface " << file_ << " (region " << name << "): " << report_.triangles
            << " triangles, bounding box " << formatPoint(report_.bounds.min, 3) << " "
            << formatPoint(report_.bounds.max, 3) << ", ";
        if (report_.closed)
            log << "closed, volume " << report_.volume << " m^3\n";
        else
            log << "open (" << report_.openEdges << " open edges)\n";
    }
    if (!geometry)
    {
        std::ostringstream message;
        message << "surface " << file_ << " of region " << name << ": " << what << " (its z from "
                << report_.bounds.min.z() << " to " << report_.bounds.max.z() << " m)";
        dict.fatal(message.str(), fileLine);
    }
    if (dimension == 2 && setup.log)
    {
        *setup.log << "    cut by the plane z = 0: bounding box " << formatPoint(geometry->bounds().min, 2)
                   << " " << formatPoint(geometry->bounds().max, 2);
        if (geometry->closed())
            *setup.log << ", area " << geometry->volume() << " m^2\n";
        else
            *setup.log << ", open\n";
    }
    setGeometry(std::move(geometry));
}

void SurfaceRegion::checkScale(const RegionBox& container) const
{
    const int dimension = setup().lattice.dimension;
    const scalar surface = largestSide(geometry().bounds(), dimension);
    const scalar tank = largestSide(container, dimension);
    if (tank <= 0 || surface <= 50 * tank) return;
    std::ostringstream message;
    message << "surface " << file_ << " of region " << name() << " spans " << surface << " m, "
            << std::lround(surface / tank) << " times the container (" << tank
            << " m): is it in millimetres? (transform { scale 0.001; })";
    dict().fatal(message.str(), dict().entry("file").line);
}

} // namespace mps::generation
