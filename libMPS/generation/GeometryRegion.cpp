#include "generation/GeometryRegion.hpp"

#include "core/Error.hpp"
#include "core/Vertical.hpp"

#include <algorithm>
#include <cmath>

namespace mps::generation {

GeometryRegion::GeometryRegion(const io::Dictionary& dict, word name, const RegionSetup& setup,
                               Role role)
    : Region(dict, std::move(name)), setup_(setup), role_(role)
{
    if (role == Role::fluid)
    {
        velocity_ = dict.getOrDefault<Vector>("velocity", Vector::Zero());
        hydrostatic_ = dict.getOrDefault<bool>("hydrostaticPressure", false);
        if (dict.found("fillLevel")) fillLevel_ = dict.get<scalar>("fillLevel");
        return;
    }
    wallLayers_ = dict.getOrDefault<int>("wallLayers", 1);
    if (wallLayers_ < 1) dict.fatal("wallLayers must be at least 1", dict.entry("wallLayers").line);
    if (role == Role::wall)
    {
        dummyLayers_ = dict.getOrDefault<int>("dummyLayers", 2);
        if (dummyLayers_ < 0)
            dict.fatal("dummyLayers must be at least 0", dict.entry("dummyLayers").line);
    }
}

std::vector<word> GeometryRegion::keywords(Role role)
{
    switch (role)
    {
    case Role::solid: return {"type", "transform", "wallLayers"};
    case Role::wall: return {"type", "transform", "wallLayers", "dummyLayers", "insidePoint"};
    case Role::fluid: return {"type", "transform", "velocity", "hydrostaticPressure", "fillLevel"};
    }
    return {};
}

void GeometryRegion::setGeometry(std::unique_ptr<Geometry> geometry)
{
    geometry_ = std::move(geometry);
    if (role_ != Role::wall) return;
    // which side holds the fluid: insidePoint's, else the inside of a closed surface, the
    // front (the side the normals point to) of an open one
    if (dict().found("insidePoint"))
    {
        Vector point = dict().get<Vector>("insidePoint");
        if (setup_.lattice.dimension == 2) point.z() = 0;
        fluidInside_ = geometry_->inside(point);
    }
    else
        fluidInside_ = geometry_->closed();
}

namespace {
RegionBox grown(RegionBox box, scalar by, int dimension)
{
    for (int d = 0; d < dimension; ++d)
    {
        box.min[d] -= by;
        box.max[d] += by;
    }
    return box;
}
} // namespace

void GeometryRegion::addTo(ParticleGenerator& generator) const
{
    const Lattice& lattice = generator.lattice();
    const scalar L0 = lattice.L0;
    const int dimension = lattice.dimension;
    const int up = verticalAxis(dimension);
    const scalar wallDepth = wallLayers_ * L0;
    const scalar band = role_ == Role::wall ? (wallLayers_ + dummyLayers_) * L0 : wallDepth;
    RegionBox box = grown(geometry_->bounds(), role_ == Role::wall ? band : 0.0, dimension);
    if (fillLevel_) box.max[up] = std::min(box.max[up], *fillLevel_);
    const word type = dict().get<word>("type");
    generator.beginRegion({.name = name(),
                           .type = type,
                           .solid = role_ == Role::solid,
                           .fillsAroundSolids = role_ == Role::fluid && fillLevel_.has_value()});

    const SiteRange range = lattice.sitesWithin(box.min, box.max);
    if (range.empty(dimension)) return;
    std::vector<SiteIndex> fluidSites;
    scalar top = -Geometry::far;
    std::vector<char> inside;
    for (long k = range.first[2]; k <= range.last[2]; ++k)
        for (long j = range.first[1]; j <= range.last[1]; ++j)
        {
            geometry_->insideRow(lattice, range.first[0], range.last[0], j, k, inside);
            for (long i = range.first[0]; i <= range.last[0]; ++i)
            {
                const bool in = inside[static_cast<std::size_t>(i - range.first[0])];
                const SiteIndex m{i, j, k};
                const Vector r = lattice.site(m);
                switch (role_)
                {
                case Role::solid:
                    if (!in) break;
                    generator.add(m, geometry_->distanceWithin(r, wallDepth) < wallDepth
                                         ? ParticleType::wall
                                         : ParticleType::dummy);
                    break;
                case Role::wall:
                {
                    if (in == fluidInside_) break;
                    const scalar distance = geometry_->distanceWithin(r, band);
                    if (distance >= band) break;
                    generator.add(m, distance < wallDepth ? ParticleType::wall : ParticleType::dummy);
                    break;
                }
                case Role::fluid:
                    if (!in || (fillLevel_ && r[up] >= *fillLevel_)) break;
                    fluidSites.push_back(m);
                    top = std::max(top, r[up] + 0.5 * L0);
                    break;
                }
            }
        }
    for (const SiteIndex& m : fluidSites)
    {
        const scalar depth = top - lattice.site(m)[up];
        generator.add(m, ParticleType::fluid, velocity_,
                      hydrostatic_ ? setup_.rho * setup_.g * depth : 0.0);
    }
}

std::optional<RegionBox> GeometryRegion::container() const
{
    if (role_ == Role::wall && fluidInside_ && geometry_->closed()) return geometry_->bounds();
    return std::nullopt;
}

std::optional<RegionBox> GeometryRegion::fluid() const
{
    if (role_ != Role::fluid) return std::nullopt;
    RegionBox box = geometry_->bounds();
    if (fillLevel_)
    {
        const int up = verticalAxis(setup_.lattice.dimension);
        box.max[up] = std::min(box.max[up], *fillLevel_);
    }
    return box;
}

Role readRole(const io::Dictionary& dict)
{
    const word role = dict.getWord("role", {"solid", "wall", "fluid"});
    return role == "solid" ? Role::solid : role == "wall" ? Role::wall : Role::fluid;
}

std::optional<std::filesystem::path> GeometryRegion::writeSurface(
    const std::filesystem::path& directory) const
{
    std::error_code failed;
    std::filesystem::create_directories(directory, failed);
    if (failed)
        throw FatalError("cannot make the directory \"" + directory.string() +
                         "\" for the surface of region " + name() + ": " + failed.message());
    const std::filesystem::path file = directory / (name() + ".vtp");
    if (!geometry().writeVTK(file)) return std::nullopt;
    return file;
}

} // namespace mps::generation
