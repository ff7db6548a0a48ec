#include "generation/SurfaceGeometry.hpp"

#include "generation/PolygonGeometry.hpp"
#include "generation/SurfaceWriter.hpp"

#include "core/Error.hpp"

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkCutter.h>
#include <vtkDataArray.h>
#include <vtkFeatureEdges.h>
#include <vtkIdList.h>
#include <vtkMassProperties.h>
#include <vtkOBJReader.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>
#include <vtkStripper.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

namespace mps::generation {

namespace {

template <class T> using Ptr = vtkSmartPointer<T>;

Vector toVector(const double p[3])
{
    return Vector(p[0], p[1], p[2]);
}

template <class Reader> Ptr<vtkAlgorithm> newReader(const std::filesystem::path& file)
{
    auto reader = Ptr<Reader>::New();
    reader->SetFileName(file.c_str());
    return reader;
}

/// The file through the reader its extension names, cleaned (shared points merged) and
/// triangulated; null with what set when it cannot be read.
Ptr<vtkPolyData> readTriangles(const std::filesystem::path& file, std::string& what)
{
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
    {
        what = "no such file";
        return nullptr;
    }
    if (!std::ifstream(file))
    {
        what = "it cannot be read (permissions?)";
        return nullptr;
    }
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    Ptr<vtkAlgorithm> reader = extension == ".stl"   ? newReader<vtkSTLReader>(file)
                               : extension == ".obj" ? newReader<vtkOBJReader>(file)
                               : extension == ".vtp" ? newReader<vtkXMLPolyDataReader>(file)
                               : extension == ".vtk" ? newReader<vtkPolyDataReader>(file)
                                                     : nullptr;
    if (!reader)
    {
        what = "its extension is not one of .stl, .obj, .vtp, .vtk";
        return nullptr;
    }
    // VTK's own complaints about a malformed file go unsaid: the error below says it
    const int warnings = vtkObject::GetGlobalWarningDisplay();
    vtkObject::GlobalWarningDisplayOff();
    auto triangles = Ptr<vtkTriangleFilter>::New();
    auto clean = Ptr<vtkCleanPolyData>::New();
    clean->SetInputConnection(reader->GetOutputPort());
    clean->PointMergingOn();
    clean->SetTolerance(0.0);
    triangles->SetInputConnection(clean->GetOutputPort());
    triangles->PassLinesOff();
    triangles->PassVertsOff();
    triangles->Update();
    vtkObject::SetGlobalWarningDisplay(warnings);
    Ptr<vtkPolyData> surface = triangles->GetOutput();
    if (surface->GetNumberOfPolys() == 0)
    {
        what = "it holds no triangle (not a " + extension.substr(1) + " surface?)";
        return nullptr;
    }
    return surface;
}

void applyTransform(vtkPolyData& surface, const Transform& transform)
{
    vtkPoints* points = surface.GetPoints();
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
        double p[3];
        points->GetPoint(i, p);
        const Vector q = transform(toVector(p));
        points->SetPoint(i, q.x(), q.y(), q.z());
    }
    points->Modified();
}

/// Bounds, closedness (no boundary or non-manifold edge), volume.
SurfaceReport inspect(vtkPolyData& surface)
{
    SurfaceReport report;
    report.triangles = surface.GetNumberOfPolys();
    double b[6];
    surface.GetBounds(b);
    report.bounds = {Vector(b[0], b[2], b[4]), Vector(b[1], b[3], b[5])};
    auto edges = Ptr<vtkFeatureEdges>::New();
    edges->SetInputData(&surface);
    edges->BoundaryEdgesOn();
    edges->NonManifoldEdgesOn();
    edges->FeatureEdgesOff();
    edges->ManifoldEdgesOff();
    edges->Update();
    vtkPolyData* open = edges->GetOutput();
    report.openEdges = open->GetNumberOfLines();
    report.closed = report.openEdges == 0;
    if (!report.closed)
    {
        auto ids = Ptr<vtkIdList>::New();
        open->GetLines()->InitTraversal();
        open->GetLines()->GetNextCell(ids);
        report.openEdgeFrom = toVector(open->GetPoint(ids->GetId(0)));
        report.openEdgeTo = toVector(open->GetPoint(ids->GetId(1)));
        return report;
    }
    auto mass = Ptr<vtkMassProperties>::New();
    mass->SetInputData(&surface);
    mass->Update();
    report.volume = mass->GetVolume();
    return report;
}

/// A surface in 3-D.
class Surface3D : public Geometry
{
public:
    Surface3D(Ptr<vtkPolyData> surface, const SurfaceReport& report)
        : surface_(std::move(surface)), report_(report)
    {
        if (!report_.closed)
        {
            // one orientation for all facets (the first facet's), cell normals for the side
            auto normals = Ptr<vtkPolyDataNormals>::New();
            normals->SetInputData(surface_);
            normals->ComputeCellNormalsOn();
            normals->ComputePointNormalsOff();
            normals->SplittingOff();
            normals->ConsistencyOn();
            normals->AutoOrientNormalsOff();
            normals->Update();
            surface_ = normals->GetOutput();
        }
        locator_->SetDataSet(surface_);
        locator_->BuildLocator();
    }

    RegionBox bounds() const override { return report_.bounds; }

    bool inside(const Vector& r) const override
    {
        if (!report_.closed) return behind(r, far);
        const std::vector<scalar> xs = crossings(r.y(), r.z());
        return (std::lower_bound(xs.begin(), xs.end(), r.x()) - xs.begin()) % 2 == 1;
    }

    void insideRow(const Lattice& lattice, long first, long last, long j, long k,
                   std::vector<char>& flags) const override
    {
        if (!report_.closed) return Geometry::insideRow(lattice, first, last, j, k, flags);
        flags.assign(static_cast<std::size_t>(std::max(0L, last - first + 1)), 0);
        const Vector start = lattice.site({first, j, k});
        const std::vector<scalar> xs = crossings(start.y(), start.z());
        std::size_t passed = 0;
        for (long i = first; i <= last; ++i)
        {
            const scalar x = lattice.site({i, j, k}).x();
            while (passed < xs.size() && xs[passed] < x) ++passed;
            flags[static_cast<std::size_t>(i - first)] = passed % 2 == 1;
        }
    }

    scalar distanceWithin(const Vector& r, scalar radius) const override
    {
        double x[3] = {r.x(), r.y(), r.z()}, closest[3], d2;
        vtkIdType cell;
        int sub;
        if (!locator_->FindClosestPointWithinRadius(x, radius, closest, cell, sub, d2)) return far;
        const scalar d = std::sqrt(d2);
        return d < radius ? d : far;
    }

    scalar volume() const override { return report_.volume; }
    bool closed() const override { return report_.closed; }

    /// The triangles, transformed.
    bool writeVTK(const std::filesystem::path& file) const override
    {
        writePolyData(*surface_, file);
        return true;
    }

private:
    /// The x of every crossing of the line (y, z) along x; the line is moved off the lattice
    /// row by a small irrational fraction of the surface's size, so that it does not run
    /// through an edge of the triangulation (where one crossing would count twice or not).
    /// VTK's locator gives the facets along the line; the crossing of each is found in the
    /// (y, z) projection, where the line is a point: inside the projected triangle, by the
    /// signs of its three edge functions, it crosses at the plane's x there.
    std::vector<scalar> crossings(scalar y, scalar z) const
    {
        const Vector size = report_.bounds.max - report_.bounds.min;
        const scalar nudge = 1e-9 * std::max(1e-30, size.norm());
        const scalar py = y + 1.4142135 * nudge, pz = z + 1.7320508 * nudge;
        double a[3] = {report_.bounds.min.x() - 1 - size.x(), py, pz};
        double b[3] = {report_.bounds.max.x() + 1 + size.x(), py, pz};
        locator_->FindCellsAlongLine(a, b, 0.0, candidates_);
        std::vector<scalar> xs;
        for (vtkIdType c = 0; c < candidates_->GetNumberOfIds(); ++c)
        {
            const vtkIdType* corner;
            vtkIdType count;
            surface_->GetCellPoints(candidates_->GetId(c), count, corner);
            if (count != 3) continue;
            double p[3][3];
            for (int v = 0; v < 3; ++v) surface_->GetPoint(corner[v], p[v]);
            // edge functions of the projected triangle at (py, pz): all of one sign inside
            scalar w[3];
            for (int v = 0; v < 3; ++v)
            {
                const double* s = p[(v + 1) % 3];
                const double* t = p[(v + 2) % 3];
                w[v] = (t[1] - s[1]) * (pz - s[2]) - (t[2] - s[2]) * (py - s[1]);
            }
            const bool positive = w[0] > 0 && w[1] > 0 && w[2] > 0;
            const bool negative = w[0] < 0 && w[1] < 0 && w[2] < 0;
            if (!positive && !negative) continue;
            const scalar total = w[0] + w[1] + w[2];
            xs.push_back((w[0] * p[0][0] + w[1] * p[1][0] + w[2] * p[2][0]) / total);
        }
        std::sort(xs.begin(), xs.end());
        return xs;
    }

    /// Behind the nearest facet of an open surface (against its normal).
    bool behind(const Vector& r, scalar radius) const
    {
        double x[3] = {r.x(), r.y(), r.z()}, closest[3], d2;
        vtkIdType cell;
        int sub;
        if (!locator_->FindClosestPointWithinRadius(x, radius, closest, cell, sub, d2))
            return false;
        double n[3];
        surface_->GetCellData()->GetNormals()->GetTuple(cell, n);
        return (r - toVector(closest)).dot(toVector(n)) < 0;
    }

    Ptr<vtkPolyData> surface_;
    SurfaceReport report_;
    Ptr<vtkStaticCellLocator> locator_ = Ptr<vtkStaticCellLocator>::New();
    Ptr<vtkIdList> candidates_ = Ptr<vtkIdList>::New();
};

/// The loops (or open polylines) where the plane z = 0 cuts the surface.
std::unique_ptr<Geometry> cutByCasePlane(Ptr<vtkPolyData> surface, bool closed, std::string& what)
{
    if (!closed)
    {
        // point normals travel with the cut: each segment of an open cut knows its front
        auto normals = Ptr<vtkPolyDataNormals>::New();
        normals->SetInputData(surface);
        normals->ComputePointNormalsOn();
        normals->SplittingOff();
        normals->ConsistencyOn();
        normals->AutoOrientNormalsOff();
        normals->Update();
        surface = normals->GetOutput();
    }
    auto plane = Ptr<vtkPlane>::New();
    plane->SetOrigin(0, 0, 0);
    plane->SetNormal(0, 0, 1);
    auto cutter = Ptr<vtkCutter>::New();
    cutter->SetInputData(surface);
    cutter->SetCutFunction(plane);
    auto clean = Ptr<vtkCleanPolyData>::New();
    clean->SetInputConnection(cutter->GetOutputPort());
    auto stripper = Ptr<vtkStripper>::New();
    stripper->SetInputConnection(clean->GetOutputPort());
    stripper->JoinContiguousSegmentsOn();
    stripper->Update();
    vtkPolyData* cut = stripper->GetOutput();
    if (cut->GetNumberOfLines() == 0)
    {
        what = "the plane z = 0 of the 2-D case does not cut it";
        return nullptr;
    }
    vtkDataArray* pointNormals = cut->GetPointData()->GetNormals();
    std::vector<PolygonGeometry::Polyline> lines;
    auto ids = Ptr<vtkIdList>::New();
    vtkCellArray* cells = cut->GetLines();
    cells->InitTraversal();
    while (cells->GetNextCell(ids))
    {
        PolygonGeometry::Polyline line;
        const vtkIdType n = ids->GetNumberOfIds();
        line.closed = n > 2 && ids->GetId(0) == ids->GetId(n - 1);
        const vtkIdType count = line.closed ? n - 1 : n;
        for (vtkIdType i = 0; i < count; ++i) line.points.push_back(toVector(cut->GetPoint(ids->GetId(i))));
        if (!line.closed && pointNormals)
            for (vtkIdType i = 0; i + 1 < count; ++i)
            {
                double a[3], b[3];
                pointNormals->GetTuple(ids->GetId(i), a);
                pointNormals->GetTuple(ids->GetId(i + 1), b);
                line.normals.push_back(0.5 * (toVector(a) + toVector(b)));
            }
        lines.push_back(std::move(line));
    }
    return std::make_unique<PolygonGeometry>(std::move(lines));
}

} // namespace

std::unique_ptr<Geometry> readSurface(const std::filesystem::path& file, const Transform& transform,
                                      int dimension, SurfaceReport& report, std::string& what)
{
    Ptr<vtkPolyData> surface = readTriangles(file, what);
    if (!surface) return nullptr;
    applyTransform(*surface, transform);
    report = inspect(*surface);
    if (dimension == 2) return cutByCasePlane(surface, report.closed, what);
    return std::make_unique<Surface3D>(surface, report);
}

} // namespace mps::generation
