#include "parallel/ParticleExchange.hpp"

#include "core/Error.hpp"
#include "parallel/ParticleBuffer.hpp"

#include <cstring>

namespace mps::parallel {

namespace {

/// Keep the particles whose keep flag is set, in their order.
void compact(ParticleSet& p, const std::vector<std::uint8_t>& keep)
{
    std::size_t next = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!keep[i]) continue;
        p.position[next] = p.position[i];
        p.velocity[next] = p.velocity[i];
        p.pressure[next] = p.pressure[i];
        p.numberDensity[next] = p.numberDensity[i];
        p.density[next] = p.density[i];
        p.freeSurface[next] = p.freeSurface[i];
        p.type[next] = p.type[i];
        p.id[next] = p.id[i];
        ++next;
    }
    p.resize(next);
}

} // namespace

ParticleExchange::ParticleExchange(const Decomposition& decomposition,
                                   const Communicator& communicator, scalar haloRadius)
    : decomposition_(&decomposition), comm_(communicator), radius_(haloRadius),
      sendIndex_(communicator.size())
{
    if (decomposition.subdomains() != communicator.size())
        throw FatalError("a decomposition into " + std::to_string(decomposition.subdomains()) +
                         " subdomains cannot run on " + std::to_string(communicator.size()) +
                         " ranks");
}

void ParticleExchange::setDecomposition(const Decomposition& decomposition)
{
    if (decomposition.subdomains() != comm_.size())
        throw FatalError("a decomposition into " + std::to_string(decomposition.subdomains()) +
                         " subdomains cannot run on " + std::to_string(comm_.size()) + " ranks");
    decomposition_ = &decomposition;
}

label ParticleExchange::migrate(ParticleSet& particles)
{
    removeHalo(particles);
    const int self = comm_.rank();
    std::vector<std::vector<char>> send(comm_.size());
    std::vector<std::uint8_t> keep(particles.size(), 1);
    label sent = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.type[i] == ParticleType::inactive) continue;
        const int owner = decomposition_->owner(particles.position[i]);
        if (owner == self) continue;
        packParticle(particles, i, send[owner]);
        keep[i] = 0;
        ++sent;
    }
    if (comm_.size() > 1)
    {
        compact(particles, keep);
        unpackParticles(comm_.exchange(send), particles);
    }
    owned_ = particles.size();
    return sent;
}

void ParticleExchange::buildHalo(ParticleSet& particles)
{
    removeHalo(particles);
    owned_ = particles.size();
    const int self = comm_.rank();
    for (auto& list : sendIndex_)
        list.clear();
    std::vector<std::vector<char>> send(comm_.size());
    for (std::size_t i = 0; i < owned_; ++i)
    {
        if (particles.type[i] == ParticleType::inactive) continue;
        decomposition_->subdomainsWithin(particles.position[i], radius_, self, within_);
        for (const int q : within_)
        {
            sendIndex_[q].push_back(static_cast<int>(i));
            packParticle(particles, i, send[q]);
        }
    }
    if (comm_.size() > 1) unpackParticles(comm_.exchange(send), particles);
    ghosts_ = particles.size() - owned_;
    lastHaloSize_ = ghosts_;
    haloBuilt_ = true;
}

void ParticleExchange::removeHalo(ParticleSet& particles)
{
    if (haloBuilt_ && particles.size() > owned_) particles.resize(owned_);
    haloBuilt_ = false;
    ghosts_ = 0;
}

std::vector<std::vector<char>> ParticleExchange::packField(const void* data,
                                                           std::size_t bytesPerValue) const
{
    const char* values = static_cast<const char*>(data);
    std::vector<std::vector<char>> send(comm_.size());
    for (int q = 0; q < comm_.size(); ++q)
    {
        send[q].resize(sendIndex_[q].size() * bytesPerValue);
        for (std::size_t k = 0; k < sendIndex_[q].size(); ++k)
            std::memcpy(send[q].data() + k * bytesPerValue,
                        values + static_cast<std::size_t>(sendIndex_[q][k]) * bytesPerValue,
                        bytesPerValue);
    }
    return send;
}

} // namespace mps::parallel
