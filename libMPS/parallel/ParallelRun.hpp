#pragma once
// What a decomposed run (mpsFoam -parallel, docs/parallel.md) adds to the solver: the ranks
// (MPI_COMM_WORLD), the decomposition of system/decomposeParDict, and the particle exchange
// with its halo. Every rank reads the same start time (the serial format) and keeps the
// particles its box owns; at the start of each step the particles that crossed are migrated
// and the halo is built, the solver refreshes the halo's fields where the algorithm needs its
// neighbours' new values, and at the end of the step the ghosts are dropped. Output is gathered
// on rank 0 in the serial format.
//
// The halo is built once per step, at r^n, with the radius re + 2 m: a particle moves at most
// m = haloMargin re within a step (the solver checks it after the prediction), so the ghosts
// within re of an owned particle at r* are all in it.

#include "parallel/Communicator.hpp"
#include "parallel/Decomposition.hpp"
#include "parallel/ParticleExchange.hpp"

#include <memory>

namespace mps::parallel {

/// The ranks, the decomposition and the exchange of a parallel run.
class ParallelRun
{
public:
    /// The largest displacement in one step, in units of the interaction radius re.
    static constexpr scalar haloMargin = 0.25;

    /// MPI_COMM_WORLD and system/decomposeParDict cut at the positions of all (every rank
    /// passes the same particles); re is the interaction radius. caseDir is borrowed.
    ParallelRun(const io::Case& caseDir, const ParticleSet& all, int dimension, scalar re);
    ParallelRun(const ParallelRun&) = delete;
    ParallelRun& operator=(const ParallelRun&) = delete;

    const Communicator& communicator() const { return comm_; }
    const Decomposition& decomposition() const { return *decomposition_; }
    const ParticleExchange& exchange() const { return *exchange_; }
    /// The largest displacement allowed in one step [m].
    scalar margin() const { return margin_; }

    /// The particles of all that this rank owns (inactive ones by their position too).
    ParticleSet owned(const ParticleSet& all) const;
    /// Start of a step: the particles that crossed go to their owners, then the halo is built.
    void startStep(ParticleSet& particles);
    /// End of a step: the ghosts are dropped; particles holds the owned ones.
    void endStep(ParticleSet& particles);
    /// The ghosts' values of field from their owners.
    template <class T> void refresh(std::vector<T>& field) const { exchange_->updateHalo(field); }

    /// Every rank's owned particles, ordered by id, on every rank.
    ParticleSet gatherAll(const ParticleSet& owned) const;
    /// Cut again (the same method and coefficients) at the positions of all, every particle
    /// as every rank holds it, and return this rank's: the load is balanced anew, and the
    /// ranks hold what a run restarted from all would start with.
    ParticleSet redecompose(const ParticleSet& all);
    /// "Particles per rank: n0 n1 ... (largest/mean 1.02); ghosts in the last halo: g0 g1 ...",
    /// the same line on every rank.
    std::string balance(const ParticleSet& owned) const;

private:
    const io::Case& caseDir_;
    int dimension_;
    Communicator comm_;
    scalar margin_;
    std::unique_ptr<Decomposition> decomposition_;
    std::unique_ptr<ParticleExchange> exchange_;
};

} // namespace mps::parallel
