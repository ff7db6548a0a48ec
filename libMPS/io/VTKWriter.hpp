#pragma once
// ParaView output: one binary .vtp (VTK XML PolyData) per write, and a .pvd collection that
// ParaView opens as one time series; in a decomposed run (mpsFoam -parallel) each rank writes
// its particles as one piece and the .pvd names a .pvtp summary of the pieces, which ParaView
// opens as one dataset. With generation/SurfaceGeometry.cpp (the surfaces of createParticlesDict,
// read and written as drawn) the only file in libMPS that includes VTK.

#include "parallel/Communicator.hpp"
#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace mps::io {

/// Writes <case>/VTK/<case>_<index>.vtp and keeps <case>/VTK/<case>.pvd listing every write;
/// written in pieces: <case>/VTK/<case>_<index>.pvtp naming <case>_<index>/<case>_<index>_<rank>.vtp.
/// <case> is the case directory's own name (of its canonical path: "-case ." is the current
/// directory's name).
class VTKWriter
{
public:
    /// One process writes every particle. Entries of an existing .pvd up to startTime are kept
    /// (a restarted run continues its series; later entries belonged to the run it replaces).
    VTKWriter(const std::filesystem::path& caseRoot, scalar startTime);
    /// Every rank of comm (MPI_COMM_WORLD) writes its own particles as one piece; rank 0 writes
    /// the summary and the .pvd. Constructed, and write() called, on every rank together.
    VTKWriter(const std::filesystem::path& caseRoot, scalar startTime,
              const parallel::Communicator& comm);
    VTKWriter(const VTKWriter&) = delete; ///< one writer per series
    VTKWriter& operator=(const VTKWriter&) = delete;

    /// Write the particles at time t (in pieces: this rank's); inactive particles are left out.
    void write(const ParticleSet& particles, scalar t, label timeIndex);

    /// Whether the file of step timeIndex is on disk, as a .vtp or a .pvtp (a restart does not
    /// write it again, whichever way it was written).
    bool exists(label timeIndex) const;

    const std::filesystem::path& pvdPath() const { return pvd_; }

    /// From now on each particle carries the point array movingPart: partOfId[id], its moving
    /// part of constant/motionProperties (floating bodies included) numbered from 0, or -1.
    void setMovingParts(std::vector<int> partOfId) { partOfId_ = std::move(partOfId); }

private:
    void writeSerial(const ParticleSet& particles, const std::string& file) const;
    void writePiece(const ParticleSet& particles, const std::string& summary, label timeIndex);
    void addToCollection(scalar t, const std::string& file);
    void writeCollection() const;
    std::string baseName(label timeIndex) const;

    struct Item
    {
        scalar time;
        std::string file;
    };
    std::filesystem::path directory_;
    std::string caseName_;
    std::filesystem::path pvd_;
    std::vector<Item> items_;
    parallel::Communicator comm_;
    bool pieces_ = false; ///< false: one process writes everything
    std::vector<int> partOfId_; ///< by id: the moving part (none: no movingPart array)
};

} // namespace mps::io
