#pragma once
// The shape of a region that is not a box: a surface read from constant/triSurface, or a
// cylinder, sphere or polygon. For the lattice it answers two questions: is a site inside,
// and how far is it from the surface. "Inside" is the enclosed side of a closed surface; for
// an open surface (a bed, a wall given as a sheet) it is the side behind it, the side its
// normals point away from.

#include "generation/Lattice.hpp"
#include "generation/Region.hpp"

#include <filesystem>
#include <limits>
#include <vector>

namespace mps::generation {

class Geometry
{
public:
    virtual ~Geometry() = default;

    /// The box the surface lies in.
    virtual RegionBox bounds() const = 0;
    virtual bool inside(const Vector& r) const = 0;
    /// Inside flags of the sites (first .. last, j, k) of one lattice row along x; by default
    /// inside() site by site.
    virtual void insideRow(const Lattice& lattice, long first, long last, long j, long k,
                           std::vector<char>& flags) const;
    /// The distance from r to the surface if it is below radius, else infinity.
    virtual scalar distanceWithin(const Vector& r, scalar radius) const = 0;
    /// The enclosed volume (area in 2-D); 0 for an open surface.
    virtual scalar volume() const = 0;
    virtual bool closed() const { return true; }
    /// Write the surface as the region draws it (moved by its transform; in 2-D the cut by
    /// the plane z = 0) to file as VTK XML PolyData; false for a shape that has no such
    /// surface (only surfaces read from files write one). A FatalError if writing fails.
    virtual bool writeVTK(const std::filesystem::path& /*file*/) const { return false; }

    static constexpr scalar far = std::numeric_limits<scalar>::infinity();
};

} // namespace mps::generation
