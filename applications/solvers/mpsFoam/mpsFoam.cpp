// mpsFoam: transient solver for incompressible free-surface flow by the Moving Particle
// Semi-implicit method, original (Koshizuka & Oka 1996) or improved (Wu, Tan & Xing 2014).

#include "core/ArgList.hpp"
#include "core/Error.hpp"
#include "core/ProgressReporter.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/PostProcess.hpp"
#include "io/Case.hpp"
#include "io/SelectionTable.hpp"
#include "io/Time.hpp"
#include "io/TimeDirectory.hpp"
#include "io/VTKWriter.hpp"
#include "motion/MovingWalls.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/LaunchedRanks.hpp"
#include "solver/CourantWarning.hpp"
#include "solver/SetDeltaT.hpp"
#include "solver/Solver.hpp"
#include "solver/StepReport.hpp"

#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <streambuf>

namespace {

volatile std::sig_atomic_t stopSignal = 0;

void onStopSignal(int signal) { stopSignal = signal; }

/// Output that goes nowhere: the log of every rank but rank 0.
class NullBuffer : public std::streambuf
{
protected:
    int overflow(int c) override { return c; }
};

/// SIGINT and SIGTERM end the run after this step, which is written; in a parallel run at the
/// same step on every rank (mpirun passes the signal on to each, not at the same instant).
void stopOnSignal(mps::io::Time& time, const mps::parallel::Communicator& comm)
{
    if (comm.size() > 1)
        stopSignal = static_cast<std::sig_atomic_t>(comm.max(mps::label(stopSignal)));
    if (!stopSignal) return;
    std::cout << "Received signal " << stopSignal << ": writing the current time and stopping"
              << std::endl;
    time.requestWriteAndStop();
}

/// The particles of the start time, with the time state restored.
mps::ParticleSet readStartTime(const mps::io::Case& caseDir, mps::io::Time& time)
{
    std::cout << "Reading particles from time " << time.startTimeName() << std::endl;
    mps::ParticleSet particles = mps::io::readTimeDirectory(caseDir.root(), time.startTimeName());
    const auto state =
        mps::io::readTimeState(caseDir.root(), time.startTimeName(), time.startTime());
    time.restore(state.value, state.index, state.deltaT);
    std::cout << "    " << particles.count(mps::ParticleType::fluid) << " fluid, "
              << particles.count(mps::ParticleType::wall) << " wall, "
              << particles.count(mps::ParticleType::dummy) << " dummy particles\n"
              << std::endl;
    return particles;
}

/// One step of the solver; an error names the step and the last time written intact.
void solveStep(mps::solver::Solver& solver, const mps::io::Time& time,
               const std::string& lastWritten)
{
    try
    {
        solver.step(time.deltaT(), time.timeIndex());
    }
    catch (const mps::FatalError& error)
    {
        throw mps::FatalError(std::string(error.what()) + "\n    at time " + time.timeName() +
                              " (step " + std::to_string(time.timeIndex()) +
                              "); nothing was written for it; the last written time " +
                              lastWritten + " is intact");
    }
}

/// The time directory and purgeWrite; all is every particle on the rank that writes (rank 0
/// of a parallel run), while the other ranks keep the time's record of writes all the same.
void writeTimeDirectory(mps::io::Time& time, const mps::ParticleSet& all, bool writes,
                        const mps::solver::Solver& solver)
{
    const std::string name = time.timeName();
    std::cout << "Writing fields at time = " << name << std::endl;
    const auto& root = time.caseDir().root();
    if (writes)
        mps::io::writeTimeDirectory(
            root, name, all, {time.value(), time.timeIndex(), time.deltaT()}, time.writeFormat(),
            time.writePrecision(),
            [&](const std::filesystem::path& uniform) { solver.writeState(uniform); });
    for (const auto& old : time.recordWrite(name))
        if (writes && old != name) std::filesystem::remove_all(root / old);
}

/// The VTK file of this time: one .vtp in a serial run; in a parallel one every rank writes
/// the particles it owns as a piece of a .pvtp (together: rank 0 gathers which pieces were
/// written for the summary), so that ParaView opens the time as one dataset.
void writeVTK(mps::io::VTKWriter& vtk, const mps::io::Time& time, const mps::ParticleSet& owned,
              const mps::parallel::Communicator& comm)
{
    mps::parallel::agreeOnErrors(comm, [&] { vtk.write(owned, time.value(), time.timeIndex()); });
}

/// The end of the log: time per phase, solver summary, particles lost, where the results are.
void reportEnd(const mps::io::Case& caseDir, const mps::solver::Solver& solver)
{
    std::cout << "\n";
    solver.timer().report(std::cout);
    if (const std::string summary = solver.summary(); !summary.empty())
        std::cout << "\n" << summary << "\n";
    std::cout << "\nParticles deactivated (left the domain): " << solver.escapedParticles()
              << "\nResults: " << caseDir.root().string() << "/VTK/" << caseDir.name()
              << ".pvd (open in ParaView)\n\nEnd\n" << std::endl;
}

} // namespace

int main(int argc, char* argv[])
{
    return mps::runGuarded([&] {
        mps::ArgList args("mpsFoam",
                          "Transient solver for incompressible free-surface flow by the Moving "
                          "Particle Semi-implicit method (original or improved MPS).");
        args.addOption("listModels", "",
                       "List every model family with the words that select its models, and exit");
        args.addOption("postProcess", "",
                       "Run the function objects on the saved times without solving, and exit");
        args.addOption("parallel", "",
                       "Run decomposed over the ranks of mpirun (system/decomposeParDict)");
        mps::functionObjects::addPostProcessOptions(args);
        if (!args.parse(argc, argv)) return 0;
        // a parallel run: every rank runs this program; rank 0 alone prints the log and
        // writes the time directories (in the serial format, from every particle gathered to
        // every rank), every rank its piece of the VTK (docs/parallel.md)
        const bool parallel = args.found("parallel");
        // mpirun -np N without -parallel would run N serial copies writing the same files;
        // seen from the launcher's environment, before anything of MPI is started
        if (!parallel) mps::parallel::checkNotLaunchedOnSeveralRanks("mpsFoam");
        const mps::parallel::Communicator comm =
            parallel ? mps::parallel::Communicator::world() : mps::parallel::Communicator();
        static NullBuffer nowhere;
        if (!comm.master()) std::cout.rdbuf(&nowhere);
        if (args.found("listModels"))
        {
            mps::io::SelectionTables::print(std::cout);
            return 0;
        }
        mps::printBanner(args);

        const mps::io::Case caseDir(args.casePath());
        if (args.found("postProcess"))
        {
            if (parallel)
                throw mps::FatalError("-postProcess runs on one rank: leave out -parallel");
            return mps::functionObjects::postProcess(caseDir, args);
        }
        for (const char* option : {"func", "time", "latestTime"})
            if (args.found(option))
                throw mps::FatalError(std::string("-") + option + " selects what -postProcess runs on; "
                                      "without -postProcess it has no meaning");
        std::cout << "Create time\n" << std::endl;
        mps::io::Time time(caseDir);
        mps::ParticleSet start = readStartTime(caseDir, time);
        mps::solver::Solver solver(caseDir, std::move(start),
                                   parallel ? mps::solver::Execution::parallel
                                            : mps::solver::Execution::serial,
                                   time.value());
        // a restart: what the time directory holds beyond the particles (floating bodies)
        if (time.value() > 0) solver.restoreState(caseDir.root() / time.startTimeName() / "uniform");
        const mps::parallel::ParallelRun* decomposed = solver.parallelRun();
        // every particle on every rank, for the writes: the solver's own in a serial run,
        // gathered in a parallel one (rank 0 writes the time directory, every rank cuts anew)
        mps::ParticleSet gathered;
        auto everyParticle = [&]() -> const mps::ParticleSet& {
            if (!decomposed) return solver.particles();
            gathered = decomposed->gatherAll(solver.particles());
            return gathered;
        };
        // the function objects run on every rank, on the particles it owns, and reduce their
        // values over comm; rank 0 writes their files
        const mps::functionObjects::RunInfo run{caseDir, time, solver.kernel(), comm,
                                                  &solver.movingWalls()};
        std::optional<mps::functionObjects::FunctionObjectList> functions;
        std::optional<mps::io::VTKWriter> vtk;
        // rank 0's output set-up (or one rank's VTK) can fail where the other ranks' cannot:
        // they fail with it
        mps::parallel::agreeOnErrors(comm, [&] {
            functions.emplace(time.controlDict(), run);
            if (decomposed)
                vtk.emplace(caseDir.root(), time.value(), comm);
            else
                vtk.emplace(caseDir.root(), time.value());
            vtk->setMovingParts(mps::motion::movingPartOfId(caseDir));
        });
        // the start time's VTK file, unless a run before this one wrote it (rank 0's view of
        // the disk decides, for every rank)
        if (comm.max(mps::label(comm.master() && vtk->exists(time.timeIndex()))) == 0)
            writeVTK(*vtk, time, solver.particles(), comm);

        std::signal(SIGINT, onStopSignal);
        std::signal(SIGTERM, onStopSignal);
        mps::ProgressReporter progress(time.value(), time.endTime());
        std::string lastWritten = time.startTimeName();
        mps::solver::CourantWarning courantWarning;

        std::cout << "\nStarting time loop\n" << std::endl;
        while (time.running())
        {
            time.readIfModified();
            stopOnSignal(time, comm);
            mps::solver::setDeltaT(time, solver, lastWritten);
            time.advance();
            courantWarning.check(std::cout, time,
                                 mps::solver::reportTimeStep(std::cout, time, solver));

            solveStep(solver, time, lastWritten);
            mps::solver::reportStep(std::cout, solver);

            {
                mps::solver::PhaseTimer::Scope output(solver.timer(), "output");
                // collectives, at the same steps on every rank (the same schedules)
                functions->execute(solver.particles(), time.writeTime());
                if (time.writeTime())
                {
                    const mps::ParticleSet& all = everyParticle();
                    mps::parallel::agreeOnErrors(comm, [&] {
                        writeTimeDirectory(time, all, comm.master(), solver);
                    });
                    writeVTK(*vtk, time, solver.particles(), comm);
                    // a parallel run starts again from what it wrote, cut anew: balanced, and
                    // on the path a restart from this time takes
                    solver.redistribute(all);
                }
                if (time.writeTime())
                {
                    if (decomposed) std::cout << decomposed->balance(solver.particles()) << "\n";
                    lastWritten = time.timeName();
                }
            }
            std::cout << mps::executionTimeLine() << "\n" << std::endl;
            progress.update(time.value());
        }
        reportEnd(caseDir, solver);
        return 0;
    });
}
