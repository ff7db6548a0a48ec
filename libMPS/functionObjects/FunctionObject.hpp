#pragma once
// Function objects: run-time post-processing listed in controlDict's functions { } and
// written under postProcessing/<name>/<startTime>/, as in OpenFOAM.

#include "io/Time.hpp"
#include "io/WriteSchedule.hpp"
#include "kernel/Kernel.hpp"
#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <memory>

namespace mps::functionObjects {

/// What every function object may need to know about the run.
struct RunInfo
{
    const io::Case& caseDir;
    const io::Time& time;
    const kernel::Kernel& kernel;
};

/// One entry of functions { }: its writeControl decides when write() is called.
class FunctionObject
{
public:
    FunctionObject(const word& name, const io::Dictionary& dict, const RunInfo& run);
    virtual ~FunctionObject() = default;

    const word& name() const { return name_; }
    /// Called after every step; writes when the schedule says so.
    void execute(const ParticleSet& particles, bool solutionWritten);

protected:
    /// Record the current state (one row of output).
    virtual void write(const ParticleSet& particles) = 0;
    /// postProcessing/<name>/<startTime>/, created on first use.
    std::filesystem::path outputDirectory() const;

    const RunInfo& run_;

private:
    word name_;
    io::WriteSchedule schedule_;
};

/// Every function object of controlDict, constructed by type name.
class FunctionObjectList
{
public:
    FunctionObjectList(const io::Dictionary& controlDict, const RunInfo& run);
    void execute(const ParticleSet& particles, bool solutionWritten);
    std::size_t size() const { return objects_.size(); }
    static const std::vector<word>& types();

private:
    std::vector<std::unique_ptr<FunctionObject>> objects_;
};

} // namespace mps::functionObjects
