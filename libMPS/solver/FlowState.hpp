#pragma once
// What both pressure schemes work on: this rank's particles with their neighbours, the walls
// that move, and the models and verbs that the semi-implicit and the weakly compressible step
// share. The Solver owns it; each scheme (SemiImplicitScheme.hpp,
// WeaklyCompressibleJandaghianShakibaeinia2020.hpp) borrows it and owns what it alone uses.
//
// A parallel run (Execution::parallel, mpsFoam -parallel; docs/parallel.md) holds this rank's
// own particles followed, during a step, by the halo of ghosts its neighbours need; the
// schemes refresh the ghosts with shareWithHalo where a verb changed what a neighbour reads.

#include "boundaries/WallPressure.hpp"
#include "freeSurface/FreeSurfaceDetector.hpp"
#include "io/Case.hpp"
#include "kernel/Kernel.hpp"
#include "motion/MovingWalls.hpp"
#include "neighbours/CellList.hpp"
#include "operators/LaplacianModel.hpp"
#include "parallel/ParallelRun.hpp"
#include "particles/ParticleSet.hpp"
#include "shifting/ParticleShifting.hpp"
#include "solver/Domain.hpp"
#include "solver/PhaseTimer.hpp"
#include "solver/PhysicalProperties.hpp"

#include <functional>
#include <memory>

namespace mps::solver {

/// One process (serial), or one rank of a decomposed run (parallel).
enum class Execution
{
    serial,
    parallel
};

/// The particles, their neighbours and the models both pressure schemes use.
struct FlowState
{
    /// particles: all of them (in a parallel run every rank passes all and keeps its own), at
    /// time startTime (where the walls of moving parts are put); solution: system/mpsSolution
    /// (its freeSurface, wallPressure and shifting models).
    FlowState(const io::Case& caseDir, ParticleSet all, Execution execution, scalar startTime,
              const io::Dictionary& solution);

    /// The cell list and the pair weights at the current positions.
    void findNeighbours();
    /// The walls of moving parts where their motion has them at t (MovingWalls.hpp).
    void moveWalls(scalar t);
    /// A parallel run: the ghosts' values of field from their owners (nothing in a serial run).
    template <class T> void shareWithHalo(std::vector<T>& field) const
    {
        if (parallel) parallel->refresh(field);
    }
    /// A parallel run: the halo built at start (this rank's positions then) holds every
    /// neighbour while no particle has moved further than its margin; an error otherwise.
    void checkHaloMargin(const vectorField& start) const;
    /// This rank's own particles (the first of the set).
    std::size_t ownedParticles() const;
    /// The sum over the ranks of a list of values (empty in a serial run: nothing to add).
    std::function<void(std::vector<scalar>&)> rankSum() const;
    label sumOverRanks(label value) const;
    scalar maxOverRanks(scalar value) const;

    PhysicalProperties properties;
    ParticleSet particles;
    std::unique_ptr<parallel::ParallelRun> parallel; ///< nullptr in a serial run
    io::Dictionary schemes;                          ///< system/mpsSchemes
    kernel::Kernel kernel;
    motion::MovingWalls movingWalls;
    Domain domain; ///< where a fluid particle may be (outside it is deactivated)
    CellList cellList;
    NeighbourList neighbours;    ///< valid after findNeighbours
    kernel::PairWeights weights; ///< valid after findNeighbours
    std::unique_ptr<operators::LaplacianModel> laplacian; ///< viscous term (and PPE matrix)
    std::unique_ptr<freeSurface::FreeSurfaceDetector> freeSurface;
    std::unique_ptr<boundaries::WallPressure> wallPressure; ///< the dummy particles' pressure
    std::unique_ptr<shifting::ParticleShifting> shifting;
    PhaseTimer timer;
};

} // namespace mps::solver
