#include "generation/SurfaceWriter.hpp"

#include "core/Error.hpp"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkContourTriangulator.h>
#include <vtkErrorCode.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

namespace mps::generation {

template <class T> using Ptr = vtkSmartPointer<T>;

void writePolyData(vtkPolyData& surface, const std::filesystem::path& file)
{
    // binary, appended raw, as the particles' series
    auto writer = Ptr<vtkXMLPolyDataWriter>::New();
    writer->SetFileName(file.c_str());
    writer->SetInputData(&surface);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    if (writer->Write() != 1 || writer->GetErrorCode() != vtkErrorCode::NoError)
        throw FatalError("VTK could not write \"" + file.string() + "\"");
}

void writeTriangles(const std::vector<Vector>& points, const std::vector<std::array<long, 3>>& triangles,
                    const std::filesystem::path& file)
{
    auto vtkPointsOut = Ptr<vtkPoints>::New();
    for (const Vector& p : points) vtkPointsOut->InsertNextPoint(p.x(), p.y(), p.z());
    auto cells = Ptr<vtkCellArray>::New();
    for (const auto& t : triangles)
    {
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        cells->InsertNextCell(3, ids);
    }
    auto surface = Ptr<vtkPolyData>::New();
    surface->SetPoints(vtkPointsOut);
    surface->SetPolys(cells);
    writePolyData(*surface, file);
}

void writeLoops(const std::vector<PolygonGeometry::Polyline>& lines, const std::filesystem::path& file)
{
    auto points = Ptr<vtkPoints>::New();
    auto all = Ptr<vtkCellArray>::New();
    auto loops = Ptr<vtkCellArray>::New();
    for (const auto& line : lines)
    {
        std::vector<vtkIdType> ids;
        for (const Vector& p : line.points) ids.push_back(points->InsertNextPoint(p.x(), p.y(), 0));
        if (line.closed && !ids.empty()) ids.push_back(ids.front());
        const auto n = static_cast<vtkIdType>(ids.size());
        all->InsertNextCell(n, ids.data());
        if (line.closed) loops->InsertNextCell(n, ids.data());
    }
    auto outline = Ptr<vtkPolyData>::New();
    outline->SetPoints(points);
    outline->SetLines(all);
    auto append = Ptr<vtkAppendPolyData>::New();
    append->AddInputData(outline);
    if (loops->GetNumberOfCells() > 0)
    {
        auto closedLoops = Ptr<vtkPolyData>::New();
        closedLoops->SetPoints(points);
        closedLoops->SetLines(loops);
        auto fill = Ptr<vtkContourTriangulator>::New();
        fill->SetInputData(closedLoops);
        fill->Update();
        auto triangles = Ptr<vtkPolyData>::New();
        triangles->SetPoints(fill->GetOutput()->GetPoints());
        triangles->SetPolys(fill->GetOutput()->GetPolys());
        append->AddInputData(triangles);
    }
    append->Update();
    writePolyData(*append->GetOutput(), file);
}

} // namespace mps::generation
