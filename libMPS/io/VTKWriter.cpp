#include "io/VTKWriter.hpp"

#include "core/Error.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkMPIController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPPolyDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>

namespace mps::io {

namespace fs = std::filesystem;

namespace {

/// The active particles as vertices with the point arrays p, U, n, type, id, freeSurface.
vtkSmartPointer<vtkPolyData> polyData(const ParticleSet& particles)
{
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> vertices;
    vtkNew<vtkDoubleArray> pressure, velocity, numberDensity;
    vtkNew<vtkIntArray> type, id, surface;
    pressure->SetName("p");
    velocity->SetName("U");
    velocity->SetNumberOfComponents(3);
    numberDensity->SetName("n");
    type->SetName("type");
    id->SetName("id");
    surface->SetName("freeSurface");

    vtkIdType k = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.type[i] == ParticleType::inactive) continue;
        const Vector& r = particles.position[i];
        points->InsertNextPoint(r.x(), r.y(), r.z());
        vertices->InsertNextCell(1, &k);
        ++k;
        pressure->InsertNextValue(particles.pressure[i]);
        velocity->InsertNextTuple(particles.velocity[i].data());
        numberDensity->InsertNextValue(particles.numberDensity[i]);
        type->InsertNextValue(static_cast<int>(particles.type[i]));
        id->InsertNextValue(static_cast<int>(particles.id[i]));
        surface->InsertNextValue(particles.freeSurface[i]);
    }

    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    data->SetVerts(vertices);
    for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{
             pressure, velocity, numberDensity, type, id, surface})
        data->GetPointData()->AddArray(a);
    return data;
}

/// Binary, appended raw: the smallest files and the fastest to read.
void configure(vtkXMLWriter& writer)
{
    writer.SetDataModeToAppended();
    writer.EncodeAppendedDataOff();
}

/// The case directory's own name, its canonical path's last component: "-case ." and
/// "-case dir/" name the directory, not "." or "" (a series VTK/.pvd), and a symbolic link
/// the directory it points to.
std::string directoryName(const fs::path& caseRoot)
{
    return fs::canonical(caseRoot).filename().string();
}

} // namespace

/// VTK's MPI controller over MPI_COMM_WORLD (the ranks of Communicator::world()), with which
/// vtkXMLPPolyDataWriter tells rank 0 which pieces were written (an empty piece is not) so
/// that its summary lists those.
struct VTKWriter::PieceController
{
    PieceController()
    {
        // once per program (VTK warns on a second Initialize); MPI is already running
        static bool initialised = false;
        if (!initialised) controller->Initialize(nullptr, nullptr, 1);
        initialised = true;
    }
    vtkNew<vtkMPIController> controller;
};

VTKWriter::VTKWriter(const fs::path& caseRoot, scalar startTime)
    : directory_(caseRoot / "VTK"), caseName_(directoryName(caseRoot)),
      pvd_(directory_ / (caseName_ + ".pvd"))
{
    fs::create_directories(directory_);
    std::ifstream in(pvd_);
    const std::regex dataSet(R"re(timestep="([^"]+)"[^>]*file="([^"]+)")re");
    for (std::string line; std::getline(in, line);)
    {
        std::smatch m;
        if (!std::regex_search(line, m, dataSet)) continue;
        const scalar t = std::stod(m[1]);
        if (t <= startTime * (1 + 1e-12) + 1e-15) items_.push_back({t, m[2]});
    }
}

VTKWriter::VTKWriter(const fs::path& caseRoot, scalar startTime,
                     const parallel::Communicator& comm)
    : VTKWriter(caseRoot, startTime)
{
    comm_ = comm;
    pieces_ = std::make_unique<PieceController>();
    vtkMPIController& controller = *pieces_->controller;
    if (controller.GetNumberOfProcesses() != comm.size() ||
        controller.GetLocalProcessId() != comm.rank())
        throw FatalError("VTK's MPI controller has rank " +
                         std::to_string(controller.GetLocalProcessId()) + " of " +
                         std::to_string(controller.GetNumberOfProcesses()) +
                         ", the run rank " + std::to_string(comm.rank()) + " of " +
                         std::to_string(comm.size()));
}

VTKWriter::~VTKWriter() = default;

void VTKWriter::write(const ParticleSet& particles, scalar t, label timeIndex)
{
    if (pieces_)
    {
        const std::string summary = baseName(timeIndex) + ".pvtp";
        writePiece(particles, summary, timeIndex);
        if (comm_.master()) addToCollection(t, summary);
    }
    else
    {
        const std::string file = baseName(timeIndex) + ".vtp";
        writeSerial(particles, file);
        addToCollection(t, file);
    }
}

void VTKWriter::writeSerial(const ParticleSet& particles, const std::string& file) const
{
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName((directory_ / file).c_str());
    writer->SetInputData(polyData(particles));
    configure(*writer);
    if (writer->Write() != 1)
        throw FatalError("VTK could not write \"" + (directory_ / file).string() + "\"");
}

void VTKWriter::writePiece(const ParticleSet& particles, const std::string& summary,
                           label timeIndex)
{
    // the pieces of an earlier run at this index (another rank count) are not this write's;
    // removed before any rank writes (agreeOnErrors: a collective, and a failure to remove
    // them stops every rank, not only rank 0)
    parallel::agreeOnErrors(comm_, [&] {
        if (!comm_.master()) return;
        std::error_code failed;
        fs::remove_all(directory_ / baseName(timeIndex), failed);
        if (!failed) fs::remove(directory_ / summary, failed);
        if (failed)
            throw FatalError("cannot remove the earlier pieces of \"" +
                             (directory_ / summary).string() + "\": " + failed.message());
    });

    // each rank writes piece <rank> as <base>/<base>_<rank>.vtp, then VTK reduces the flags
    // of the pieces written (an empty one is not) to rank 0, which writes the summary naming
    // them. A rank whose piece fails (a full disk) returns before that reduction and leaves the
    // others in it: not handled (docs/parallel.md)
    vtkNew<vtkXMLPPolyDataWriter> writer;
    writer->SetController(pieces_->controller);
    writer->SetFileName((directory_ / summary).c_str());
    writer->SetInputData(polyData(particles));
    writer->SetNumberOfPieces(comm_.size());
    writer->SetStartPiece(comm_.rank());
    writer->SetEndPiece(comm_.rank());
    writer->SetUseSubdirectory(true);
    configure(*writer);
    if (writer->Write() != 1)
        throw FatalError("VTK could not write piece " + std::to_string(comm_.rank()) + " of \"" +
                         (directory_ / summary).string() + "\"");
}

void VTKWriter::addToCollection(scalar t, const std::string& file)
{
    std::erase_if(items_, [&](const Item& item) {
        return std::abs(item.time - t) <= 1e-12 * std::max(1.0, std::abs(t)) || item.file == file;
    });
    const auto at = std::find_if(items_.begin(), items_.end(),
                                 [&](const Item& item) { return item.time > t; });
    items_.insert(at, {t, file});
    writeCollection();
}

void VTKWriter::writeCollection() const
{
    // written to a temporary name and renamed, so ParaView never reads half a file
    const fs::path tmp = pvd_.string() + ".tmp";
    {
        std::ofstream os(tmp);
        os << "<?xml version=\"1.0\"?>\n"
              "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
              "  <Collection>\n";
        os << std::setprecision(12);
        for (const auto& item : items_)
            os << "    <DataSet timestep=\"" << item.time << "\" group=\"\" part=\"0\" file=\""
               << item.file << "\"/>\n";
        os << "  </Collection>\n</VTKFile>\n";
    }
    fs::rename(tmp, pvd_);
}

std::string VTKWriter::baseName(label timeIndex) const
{
    return caseName_ + "_" + std::to_string(timeIndex);
}

bool VTKWriter::exists(label timeIndex) const
{
    return fs::exists(directory_ / (baseName(timeIndex) + ".vtp")) ||
           fs::exists(directory_ / (baseName(timeIndex) + ".pvtp"));
}

} // namespace mps::io
