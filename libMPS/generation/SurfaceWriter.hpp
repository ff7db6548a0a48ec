#pragma once
// Surfaces as drawn, to VTK XML PolyData (.vtp) for paraMPS: a triangulated surface, or the
// loops and polylines of a 2-D region with the inside of the closed loops filled (VTK's contour
// triangulator: concave loops and holes are filled right). Every write failure is a FatalError
// naming the file.

#include "generation/PolygonGeometry.hpp"

#include <filesystem>

class vtkPolyData;

namespace mps::generation {

void writePolyData(vtkPolyData& surface, const std::filesystem::path& file);
/// Triangles (corner indices into points).
void writeTriangles(const std::vector<Vector>& points, const std::vector<std::array<long, 3>>& triangles,
                    const std::filesystem::path& file);
/// Lines in the plane z = 0, the closed ones filled.
void writeLoops(const std::vector<PolygonGeometry::Polyline>& lines, const std::filesystem::path& file);

} // namespace mps::generation
