#include "io/VTKWriter.hpp"

#include "core/Error.hpp"
#include "io/Case.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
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

/// The active particles as vertices with the point arrays p, U, n, type, id, freeSurface,
/// rho when the particles carry a density (the weakly compressible scheme) and movingPart when
/// partOfId is given.
vtkSmartPointer<vtkPolyData> polyData(const ParticleSet& particles, const std::vector<int>& partOfId)
{
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> vertices;
    vtkNew<vtkDoubleArray> pressure, velocity, numberDensity, density;
    const bool withDensity = particles.hasDensity();
    vtkNew<vtkIntArray> type, id, surface;
    pressure->SetName("p");
    velocity->SetName("U");
    velocity->SetNumberOfComponents(3);
    numberDensity->SetName("n");
    density->SetName("rho");
    type->SetName("type");
    id->SetName("id");
    surface->SetName("freeSurface");
    vtkNew<vtkIntArray> part;
    part->SetName("movingPart");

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
        if (withDensity) density->InsertNextValue(particles.density[i]);
        type->InsertNextValue(static_cast<int>(particles.type[i]));
        id->InsertNextValue(static_cast<int>(particles.id[i]));
        surface->InsertNextValue(particles.freeSurface[i]);
        if (!partOfId.empty())
        {
            const label n = particles.id[i];
            part->InsertNextValue(n >= 0 && n < static_cast<label>(partOfId.size()) ? partOfId[n] : -1);
        }
    }

    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    data->SetVerts(vertices);
    for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{
             pressure, velocity, numberDensity, type, id, surface})
        data->GetPointData()->AddArray(a);
    if (withDensity) data->GetPointData()->AddArray(density);
    if (!partOfId.empty()) data->GetPointData()->AddArray(part);
    return data;
}

/// Binary, appended raw: the smallest files and the fastest to read.
void configure(vtkXMLWriter& writer)
{
    writer.SetDataModeToAppended();
    writer.EncodeAppendedDataOff();
}

/// Write, and whether it worked: VTK's Write() returns 1 on a full disk too (its error code
/// says it; seen on a full tmpfs, the pieces and the .vtp cut short).
bool written(vtkXMLWriter& writer)
{
    return writer.Write() == 1 && writer.GetErrorCode() == vtkErrorCode::NoError;
}

/// VTK's parallel PolyData writer, its summary listing the pieces that the ranks of a
/// Communicator report written. VTK's own report is a reduction over its MPI controller that
/// only the ranks whose piece was written join: a rank whose piece fails returns before it and
/// leaves the others waiting. Here every rank joins the report once, written, empty or failed
/// (reportPieces: rank 0 from PrepareSummaryFile, VTK's hook before the summary, or after its
/// Write if its own piece failed; the others, which write no summary, after their Write).
class PieceWriter : public vtkXMLPPolyDataWriter
{
public:
    static PieceWriter* New();
    vtkTypeMacro(PieceWriter, vtkXMLPPolyDataWriter);

    /// Write piece comm.rank() of comm.size(); rank 0 also the summary. Every rank throws if
    /// any rank's piece failed: its own failure, or one saying another rank's.
    void writeOn(const parallel::Communicator& comm)
    {
        comm_ = &comm;
        reported_ = false;
        SetNumberOfPieces(comm.size());
        SetStartPiece(comm.rank());
        SetEndPiece(comm.rank());
        SetWriteSummaryFile(comm.master());
        const bool wrote = written(*this);
        if (!reported_) reportPieces(wrote);
        if (!wrote)
            throw FatalError("VTK could not write \"" + std::string(GetFileName()) + "\" (piece " +
                             std::to_string(comm.rank()) + (comm.master() ? " or the summary)" : ")"));
        if (failedElsewhere_)
            throw FatalError("VTK could not write the piece of another rank of \"" +
                             std::string(GetFileName()) + "\"");
    }

protected:
    PieceWriter() { SetController(nullptr); }

    void PrepareSummaryFile() override { reportPieces(true); }

private:
    /// Every rank's (written, failed); on rank 0 the flags of the pieces the summary lists.
    void reportPieces(bool wrote)
    {
        reported_ = true;
        const int rank = comm_->rank();
        const std::vector<char> mine{static_cast<char>(wrote && PieceWrittenFlags[rank] != 0),
                                     static_cast<char>(!wrote)};
        const std::vector<char> all = comm_->allGather(mine);
        failedElsewhere_ = false;
        for (int q = 0; q < comm_->size(); ++q)
        {
            // the flags exist once VTK has started this write (not if it failed before)
            if (PieceWrittenFlags) PieceWrittenFlags[q] = static_cast<unsigned char>(all[2 * q]);
            failedElsewhere_ = failedElsewhere_ || (q != rank && all[2 * q + 1] != 0);
        }
    }

    const parallel::Communicator* comm_ = nullptr;
    bool reported_ = false;
    bool failedElsewhere_ = false;
};
vtkStandardNewMacro(PieceWriter);

} // namespace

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
    pieces_ = true;
}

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
    writer->SetInputData(polyData(particles, partOfId_));
    configure(*writer);
    if (!written(*writer))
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

    // each rank writes piece <rank> as <base>/<base>_<rank>.vtp (none if it is empty); rank 0
    // the summary naming the pieces written
    vtkNew<PieceWriter> writer;
    writer->SetFileName((directory_ / summary).c_str());
    writer->SetInputData(polyData(particles, partOfId_));
    writer->SetUseSubdirectory(true);
    configure(*writer);
    writer->writeOn(comm_);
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
