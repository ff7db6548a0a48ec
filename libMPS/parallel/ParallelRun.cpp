#include "parallel/ParallelRun.hpp"

#include "parallel/ParticleBuffer.hpp"

#include <algorithm>
#include <iostream>
#include <numeric>
#include <sstream>

namespace mps::parallel {

ParallelRun::ParallelRun(const io::Case& caseDir, const ParticleSet& all, int dimension, scalar re)
    : caseDir_(caseDir), dimension_(dimension), comm_(Communicator::world()),
      margin_(haloMargin * re)
{
    const scalar haloRadius = re + 2 * margin_;
    decomposition_ = readDecomposition(caseDir, comm_.size(),
                                       DecompositionInput{dimension, all.position, haloRadius});
    exchange_ = std::make_unique<ParticleExchange>(*decomposition_, comm_, haloRadius);
}

ParticleSet ParallelRun::owned(const ParticleSet& all) const
{
    ParticleSet mine;
    for (std::size_t i = 0; i < all.size(); ++i)
    {
        if (decomposition_->owner(all.position[i]) != comm_.rank()) continue;
        mine.add(all.position[i], all.type[i], all.id[i]);
        const std::size_t k = mine.size() - 1;
        mine.velocity[k] = all.velocity[i];
        mine.pressure[k] = all.pressure[i];
        mine.numberDensity[k] = all.numberDensity[i];
        mine.density[k] = all.density[i];
        mine.freeSurface[k] = all.freeSurface[i];
    }
    return mine;
}

void ParallelRun::startStep(ParticleSet& particles)
{
    exchange_->migrate(particles);
    exchange_->buildHalo(particles);
}

void ParallelRun::endStep(ParticleSet& particles)
{
    exchange_->removeHalo(particles);
}

namespace {

/// The particles of the buffers, ordered by id.
ParticleSet byId(const std::vector<std::vector<char>>& buffers)
{
    ParticleSet all;
    unpackParticles(buffers, all);
    // by id: the output does not depend on the number of ranks or on where each particle is
    std::vector<int> order(all.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return all.id[a] < all.id[b]; });
    ParticleSet scratch;
    all.permute(order, scratch);
    return all;
}

std::vector<char> packed(const ParticleSet& owned)
{
    std::vector<char> bytes;
    for (std::size_t i = 0; i < owned.size(); ++i)
        packParticle(owned, i, bytes);
    return bytes;
}

} // namespace

ParticleSet ParallelRun::gatherAll(const ParticleSet& owned) const
{
    const std::vector<char> all = comm_.allGather(packed(owned));
    return byId({all});
}

ParticleSet ParallelRun::redecompose(const ParticleSet& all)
{
    const scalar haloRadius = exchange_->haloRadius();
    // read again as at the start, so that it cuts as a restart would (quietly: it was logged)
    std::streambuf* log = std::cout.rdbuf(nullptr);
    std::unique_ptr<Decomposition> fresh;
    try
    {
        fresh = readDecomposition(caseDir_, comm_.size(),
                                  DecompositionInput{dimension_, all.position, haloRadius});
    }
    catch (...)
    {
        std::cout.rdbuf(log);
        throw;
    }
    std::cout.rdbuf(log);
    exchange_->setDecomposition(*fresh);
    decomposition_ = std::move(fresh);
    return owned(all);
}

std::string ParallelRun::balance(const ParticleSet& owned) const
{
    const auto counts = comm_.allGather(labelField{static_cast<label>(owned.size())});
    label total = 0, largest = 0;
    std::ostringstream s;
    s << "Particles per rank:";
    for (const label n : counts)
    {
        s << ' ' << n;
        total += n;
        largest = std::max(largest, n);
    }
    const double mean = static_cast<double>(total) / static_cast<double>(counts.size());
    s << " (largest/mean " << (mean > 0 ? static_cast<double>(largest) / mean : 1.0) << ")";
    // the halo of the last step (none before the first)
    const auto ghosts =
        comm_.allGather(labelField{static_cast<label>(exchange_->lastHaloSize())});
    s << "; ghosts in the last halo:";
    for (const label g : ghosts) s << ' ' << g;
    return s.str();
}

} // namespace mps::parallel
