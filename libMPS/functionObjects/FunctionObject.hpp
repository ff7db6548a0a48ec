#pragma once
// Function objects: run-time post-processing listed in controlDict's functions { } and
// written under postProcessing/<name>/<startTime>/, as in OpenFOAM. Each entry chooses its
// model by `type` from the table functionObjects(): probes (Probes.hpp), pressureSensor
// (PressureSensor.hpp), surgeFront (SurgeFront.hpp), waterHeight (WaterHeight.hpp),
// freeSurfaceStatistics (FreeSurfaceStatistics.hpp), forces (Forces.hpp),
// sixDoFRigidBodyState (SixDoFRigidBodyState.hpp).
//
// In a decomposed run (mpsFoam -parallel) every rank runs every function object at the same
// steps (the schedules are the same on every rank) on the particles it owns: each computes its
// partial result (sums, extremes, counts), reduces it over the ranks through the communicator,
// and rank 0 writes the row. A ghost is another rank's owned particle and is left out (the
// solver drops the ghosts at the end of a step, before the function objects run), so each
// particle counts once. In a serial run the reductions return their argument: the rows are
// those of a serial evaluation, bit for bit.

#include "io/SelectionTable.hpp"
#include "io/Time.hpp"
#include "io/WriteSchedule.hpp"
#include "kernel/Kernel.hpp"
#include "motion/MotionFunction.hpp"
#include "parallel/Communicator.hpp"
#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <memory>
#include <optional>

namespace mps::motion {
class MovingWalls;
}

namespace mps::functionObjects {

/// What every function object may need to know about the run.
struct RunInfo
{
    const io::Case& caseDir;
    const io::Time& time;
    const kernel::Kernel& kernel;
    /// The ranks whose particles the function objects reduce over (one rank, no MPI, unless
    /// the run is decomposed).
    parallel::Communicator comm = {};
    /// The run's moving parts and floating bodies at the current time (null: none known).
    const motion::MovingWalls* movingWalls = nullptr;
};

/// One entry of functions { }: its writeControl decides when write() is called.
class FunctionObject
{
public:
    /// dict is the entry functions { <name> { ... } }.
    FunctionObject(const io::Dictionary& dict, const word& name, const RunInfo& run);
    virtual ~FunctionObject() = default;

    const word& name() const { return name_; }
    /// Called after every step, on every rank; writes when the schedule says so.
    void execute(const ParticleSet& particles, bool solutionWritten);
    /// Record the current state (one row of output), due or not: on every rank from the
    /// particles it owns (a collective in a decomposed run), written by rank 0.
    virtual void write(const ParticleSet& particles) = 0;
    /// Once, at the first write, on every rank: a warning (the entry's file and line) for each
    /// point outside the box of all the particles (walls and dummies included; the component
    /// ignoredAxis, a gauge's vertical, left out): it can only ever record nothing.
    void warnOfPointsOutside(const ParticleSet& particles);

protected:
    /// Whether this rank writes the output files (rank 0, or the one rank of a serial run).
    bool writesOutput() const { return run_.comm.master(); }
    /// postProcessing/<name>/<startTime>/, created on first use (by the rank that writes).
    std::filesystem::path outputDirectory() const;
    /// The points the object samples (probes, sensors, gauges; what names one in the log) and
    /// the entry that gives them, checked at the first write: see warnOfPointsOutside.
    void setPoints(std::vector<Vector> points, std::string what, const io::Dictionary& dict,
                   const std::string& keyword, int ignoredAxis = -1);
    /// The entry's movingPart <name>, if it has one: its points are where they are at t = 0
    /// and move with that part of constant/motionProperties (a sensor on a moving wall).
    void readMovingPart(const io::Dictionary& dict);
    /// Where the point given at x0 is at the current time (x0 without a moving part).
    Vector placed(const Vector& x0) const;
    /// The direction given as n, turned with the moving part.
    Vector turned(const Vector& n) const;

    const RunInfo& run_;

private:
    /// postProcessing/<name>/<startTime>/, whether or not it exists.
    std::filesystem::path directory() const;

    word name_;
    io::WriteSchedule schedule_;
    std::unique_ptr<motion::MotionFunction> movingPart_;
    struct Points
    {
        std::vector<Vector> points;
        std::string what, file;
        int line = 0, ignoredAxis = -1;
        bool checked = false;
    } points_;
};

/// The function objects by type, constructed from their entry, its name and the run.
using FunctionObjectTable = io::SelectionTable<FunctionObject, const word&, const RunInfo&>;
FunctionObjectTable& functionObjects();

/// The function objects of controlDict's functions { }, in file order.
class FunctionObjectList
{
public:
    /// Every entry, or only the one called only (an error listing the names if none is).
    FunctionObjectList(const io::Dictionary& controlDict, const RunInfo& run,
                       const std::optional<word>& only = std::nullopt);
    /// After every step: each object writes when its schedule says so.
    void execute(const ParticleSet& particles, bool solutionWritten);
    /// One row from every object, whatever its schedule (post-processing a saved time).
    void write(const ParticleSet& particles);
    std::size_t size() const { return objects_.size(); }

private:
    std::vector<std::unique_ptr<FunctionObject>> objects_;
};

} // namespace mps::functionObjects
