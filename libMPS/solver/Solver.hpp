#pragma once
// The MPS solver: every model chosen once from the case's dictionaries before the time loop,
// then one step at a time:
//   reorder               every few steps, sort the particles by cell (memory locality only)
//   distribute            parallel: particles that crossed go to their rank, the halo is built
//   pressureScheme        advance r, v, p by dt (solver/PressureScheme.hpp): semiImplicit (the
//                         paper's prediction, PPE and correction, SemiImplicitScheme.hpp; the
//                         default) or weaklyCompressible (explicit substeps,
//                         WeaklyCompressibleJandaghianShakibaeinia2020.hpp)
//   collect               parallel: the ghosts are dropped
//   removeEscaped         particles leaving the domain are deactivated
//   checkSolution         a particle that ran away or is not finite stops the run
// The particles, their neighbours and the models both schemes use are the FlowState
// (FlowState.hpp); each scheme owns what it alone uses. Serial runs do no parallel step.

#include "io/Case.hpp"
#include "solver/FlowState.hpp"
#include "solver/PressureScheme.hpp"

#include <filesystem>
#include <memory>

namespace mps::solver {

/// Owns the flow and the pressure scheme; advances the particles one step at a time.
class Solver
{
public:
    /// particles: all of them (in a parallel run every rank passes all and keeps its own), at
    /// time startTime (where the walls of moving parts are put).
    Solver(const io::Case& caseDir, ParticleSet particles,
           Execution execution = Execution::serial, scalar startTime = 0);
    /// The pressure scheme holds a reference to the flow: the Solver is neither copied nor moved.
    Solver(const Solver&) = delete;
    Solver& operator=(const Solver&) = delete;

    /// Advance the particles by dt, from time() to time() + dt; timeIndex (the number of the
    /// step being taken) decides when the particles are reordered, so that a restarted run
    /// reorders as the uninterrupted one did.
    void step(scalar dt, label timeIndex);
    /// The time the particles are at.
    scalar time() const { return time_; }

    /// The largest stable step under eqs. (12)-(14) at maxCo.
    scalar stableDeltaT(scalar maxCo) const;
    scalar maxFluidSpeed() const;

    /// The particles of this rank (all of them in a serial run).
    const ParticleSet& particles() const { return flow_.particles; }
    /// Over every rank: fluid particles, and particles on the free surface.
    label fluidParticles() const;
    label surfaceParticles() const;
    /// A parallel run: cut the domain again at the positions of all (every particle, as every
    /// rank holds it, ordered by id) and keep this rank's, as a run restarted from them would
    /// (mpsFoam does it at every write: balance, and restarts that match). Serial: nothing.
    void redistribute(const ParticleSet& all);
    /// The ranks and the decomposition of a parallel run (nullptr in a serial run).
    const parallel::ParallelRun* parallelRun() const { return flow_.parallel.get(); }
    const PhysicalProperties& properties() const { return flow_.properties; }
    const kernel::Kernel& kernel() const { return flow_.kernel; }
    /// The PPE's last solve and its linear solver (nullptr for a scheme without a PPE).
    const pressure::SolverPerformance* lastSolve() const { return scheme_->lastSolve(); }
    const pressure::LinearSolver* linearSolver() const { return scheme_->linearSolver(); }
    const PressureScheme& pressureScheme() const { return *scheme_; }
    /// The end of the log's line on the run's solves or searches (PressureScheme::summary).
    std::string summary() const { return scheme_->summary(); }
    label escapedParticles() const { return escaped_; }
    const PhaseTimer& timer() const { return flow_.timer; }
    const motion::MovingWalls& movingWalls() const { return flow_.movingWalls; }
    /// What a restart needs beyond the particles (the floating bodies' state), into a time's
    /// uniform/ directory, and back from the start time's.
    void writeState(const std::filesystem::path& uniform) const;
    void restoreState(const std::filesystem::path& uniform);
    /// The same timer, for the application to add its own phases (output).
    PhaseTimer& timer() { return flow_.timer; }

private:
    // The verbs of one step
    void reorder(label timeIndex);
    void distribute();
    void collect();
    void removeEscaped();
    void checkSolution(scalar dt) const;
    void checkSolutionHere(scalar dt) const;

    io::Dictionary solution_; ///< system/mpsSolution
    FlowState flow_;
    std::unique_ptr<PressureScheme> scheme_;
    scalar time_ = 0;
    label escaped_ = 0;
    label reorderInterval_ = 10;
    std::vector<int> order_;
    ParticleSet reorderScratch_;
};

} // namespace mps::solver
