// mpsFoam: transient solver for incompressible free-surface flow by the Moving Particle
// Semi-implicit method, original (Koshizuka & Oka 1996) or improved (Wu, Tan & Xing 2014).

#include "core/ArgList.hpp"
#include "core/Error.hpp"
#include "core/ProgressReporter.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "io/Case.hpp"
#include "io/Time.hpp"
#include "io/TimeDirectory.hpp"
#include "io/VTKWriter.hpp"
#include "solver/Solver.hpp"
#include "solver/TimeStepControl.hpp"

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace {

volatile std::sig_atomic_t stopSignal = 0;

void onStopSignal(int signal) { stopSignal = signal; }

/// The time directory, its VTK file, and purgeWrite.
void writeSolution(mps::io::Time& time, const mps::solver::Solver& solver,
                   mps::io::VTKWriter& vtk)
{
    const std::string name = time.timeName();
    std::cout << "Writing fields at time = " << name << std::endl;
    const auto& root = time.caseDir().root();
    mps::io::writeTimeDirectory(root, name, solver.particles(),
                                {time.value(), time.timeIndex(), time.deltaT()},
                                time.writeFormat(), time.writePrecision());
    vtk.write(solver.particles(), time.value(), time.timeIndex());
    for (const auto& old : time.recordWrite(name))
        if (old != name) std::filesystem::remove_all(root / old);
}

} // namespace

int main(int argc, char* argv[])
{
    return mps::runGuarded([&] {
        mps::ArgList args("mpsFoam",
                          "Transient solver for incompressible free-surface flow by the Moving "
                          "Particle Semi-implicit method (original or improved MPS).");
        if (!args.parse(argc, argv)) return 0;
        mps::printBanner(args);

        const mps::io::Case caseDir(args.casePath());
        std::cout << "Create time\n" << std::endl;
        mps::io::Time time(caseDir);

        std::cout << "Reading particles from time " << time.startTimeName() << std::endl;
        mps::ParticleSet particles = mps::io::readTimeDirectory(caseDir.root(), time.startTimeName());
        const auto state = mps::io::readTimeState(caseDir.root(), time.startTimeName(), time.startTime());
        time.restore(state.value, state.index, state.deltaT);
        std::cout << "    " << particles.count(mps::ParticleType::fluid) << " fluid, "
                  << particles.count(mps::ParticleType::wall) << " wall, "
                  << particles.count(mps::ParticleType::dummy) << " dummy particles\n"
                  << std::endl;

        mps::solver::Solver solver(caseDir, std::move(particles));
        const mps::functionObjects::RunInfo run{caseDir, time, solver.kernel()};
        mps::functionObjects::FunctionObjectList functions(time.controlDict(), run);
        mps::io::VTKWriter vtk(caseDir.root(), time.value());
        if (!std::filesystem::exists(caseDir.root() / "VTK" /
                                     (caseDir.name() + "_" + std::to_string(time.timeIndex()) + ".vtp")))
            vtk.write(solver.particles(), time.value(), time.timeIndex());

        std::signal(SIGINT, onStopSignal);
        std::signal(SIGTERM, onStopSignal);
        mps::ProgressReporter progress(time.value(), time.endTime());
        const mps::scalar L0 = solver.properties().L0;
        std::string lastWritten = time.startTimeName();

        std::cout << "\nStarting time loop\n" << std::endl;
        while (time.running())
        {
            time.readIfModified();
            if (stopSignal)
            {
                std::cout << "Received signal " << stopSignal
                          << ": writing the current time and stopping" << std::endl;
                time.requestWriteAndStop();
            }
            if (time.adjustTimeStep())
            {
                const mps::scalar stable = solver.stableDeltaT(time.maxCo());
                // a particle running away shrinks the step without end: stop instead
                if (stable < 1e-6 * time.maxDeltaT())
                {
                    std::ostringstream message;
                    message << "the solution has diverged: the Courant limit has cut deltaT to "
                            << stable << " s (the fastest particle moves at "
                            << solver.maxFluidSpeed() << " m/s) at time " << time.timeName()
                            << "; the last written time " << lastWritten << " is intact";
                    throw mps::FatalError(message.str());
                }
                time.setDeltaT(std::min(stable, 1.2 * time.deltaT()));
            }
            const mps::scalar vMax = solver.maxFluidSpeed();
            time.advance();
            std::cout << "Courant Number max: "
                      << mps::solver::courantNumber(vMax, time.deltaT(), L0)
                      << "\ndeltaT = " << time.deltaT() << "\nTime = " << time.timeName() << "\n"
                      << std::endl;
            try
            {
                solver.step(time.deltaT(), time.timeIndex());
            }
            catch (const mps::FatalError& error)
            {
                throw mps::FatalError(std::string(error.what()) + "\n    at time " +
                                      time.timeName() + " (step " +
                                      std::to_string(time.timeIndex()) +
                                      "); nothing was written for it; the last written time " +
                                      lastWritten + " is intact");
            }
            const auto& perf = solver.lastSolve();
            std::cout << perf.solverName << ":  Solving for p, Initial residual = "
                      << perf.initialResidual << ", Final residual = " << perf.finalResidual
                      << ", No Iterations " << perf.iterations << "\n";
            if (!perf.converged)
                std::cout << "--> WARNING: the pressure solver did not converge" << "\n";
            std::cout << "Particles: " << solver.particles().count(mps::ParticleType::fluid)
                      << " fluid, " << std::count(solver.particles().freeSurface.begin(),
                                                  solver.particles().freeSurface.end(), 1)
                      << " on the free surface\n";

            {
                mps::solver::PhaseTimer::Scope output(solver.timer(), "output");
                functions.execute(solver.particles(), time.writeTime());
                if (time.writeTime())
                {
                    writeSolution(time, solver, vtk);
                    lastWritten = time.timeName();
                }
            }
            std::cout << mps::executionTimeLine() << "\n" << std::endl;
            progress.update(time.value());
        }

        std::cout << "\n";
        solver.timer().report(std::cout);
        if (const std::string summary = solver.linearSolver().summary(); !summary.empty())
            std::cout << "\n" << summary << "\n";
        std::cout << "\nParticles deactivated (left the domain): " << solver.escapedParticles()
                  << "\nResults: " << caseDir.root().string() << "/VTK/" << caseDir.name()
                  << ".pvd (open in ParaView)\n\nEnd\n" << std::endl;
        return 0;
    });
}
