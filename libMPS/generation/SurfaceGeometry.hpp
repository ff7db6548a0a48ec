#pragma once
// A triangulated surface read from a file with VTK's readers (STL ASCII or binary, OBJ, VTP,
// legacy VTK), moved by the region's transform. In 3-D, a site is inside a closed surface by
// the parity of the surface's crossings along its lattice row (one line a row, through the
// facets VTK's cell locator finds along it), and its distance to the surface is the cell
// locator's; an open surface's inside is behind the facet nearest to the site. In 2-D the
// surface is first cut by the case's plane z = 0 (VTK's cutter), and the loops of the cut are
// a PolygonGeometry. Either writes itself as drawn (Geometry::writeVTK) with VTK's XML
// PolyData writer.

#include "generation/Geometry.hpp"
#include "generation/Transform.hpp"

#include <filesystem>
#include <memory>
#include <string>

class vtkPolyData;

namespace mps::generation {

/// What the log says of a surface, and what its checks found.
struct SurfaceReport
{
    long triangles = 0;
    RegionBox bounds;
    bool closed = true;
    long openEdges = 0;
    Vector openEdgeFrom, openEdgeTo;  ///< the first open edge, when not closed
    scalar volume = 0;                ///< enclosed, when closed
};

/// Read a surface file: the file's error (missing, unreadable, not a surface) is a message
/// in what; returns null then.
std::unique_ptr<Geometry> readSurface(const std::filesystem::path& file, const Transform& transform,
                                      int dimension, SurfaceReport& report, std::string& what);

} // namespace mps::generation
