#pragma once
// The particles of a decomposed run move between ranks in two ways (docs/parallel.md):
//   migrate     a particle whose position another rank's box owns is sent to that rank and
//               removed here: each particle is owned by exactly one rank.
//   buildHalo   copies (ghosts) of the particles of the other ranks that lie within the halo
//               radius (the interaction radius re) of this rank's box are appended after the
//               owned particles, so that every owned particle sees all its neighbours;
//   updateHalo  refreshes one field of the ghosts from their owners, along the same lists,
//               after the owners computed it (number density, surface flags, pressure).
// A particle is sent as all of ParticleSet (position, velocity, pressure, number density,
// density, surface flag, type, id). Inactive particles (left the domain) neither migrate nor appear in
// halos: they take part in nothing. Order is deterministic: particles kept stay in their order,
// arrivals are appended by source rank and, within one, in the sender's order.

#include "parallel/Communicator.hpp"
#include "parallel/Decomposition.hpp"
#include "particles/ParticleSet.hpp"

namespace mps::parallel {

/// Migration and halo of a ParticleSet between the ranks of a decomposition.
class ParticleExchange
{
public:
    /// decomposition and communicator are borrowed; haloRadius [m] is the interaction radius.
    ParticleExchange(const Decomposition& decomposition, const Communicator& communicator,
                     scalar haloRadius);

    /// Remove the ghosts (if any), then send every particle owned elsewhere to its owner.
    /// Returns the number of particles this rank sent.
    label migrate(ParticleSet& particles);
    /// Append the ghosts: the other ranks' particles within the halo radius of this box.
    /// particles holds owned particles only on entry (after migrate, or removeHalo).
    void buildHalo(ParticleSet& particles);
    /// The ghosts' values of field (one value per particle, owned then ghosts) from their
    /// owners, in the halo of the last buildHalo.
    template <class T> void updateHalo(std::vector<T>& field) const;
    /// Drop the ghosts.
    void removeHalo(ParticleSet& particles);

    /// Exchange by another decomposition from now on (a re-decomposition; borrowed, of as many
    /// subdomains). Call it without ghosts.
    void setDecomposition(const Decomposition& decomposition);

    /// Particles owned here: indices [0, owned()) of the set; ghosts follow.
    std::size_t owned() const { return owned_; }
    std::size_t ghosts() const { return ghosts_; }
    /// Ghosts of the last buildHalo (kept after removeHalo, for the log).
    std::size_t lastHaloSize() const { return lastHaloSize_; }
    /// The indices of owned particles sent to each rank in the last buildHalo.
    const std::vector<std::vector<int>>& haloSendLists() const { return sendIndex_; }
    const Communicator& communicator() const { return comm_; }
    scalar haloRadius() const { return radius_; }

private:
    std::vector<std::vector<char>> packField(const void* data, std::size_t bytesPerValue) const;

    const Decomposition* decomposition_;
    const Communicator& comm_;
    scalar radius_;
    std::size_t owned_ = 0;
    std::size_t ghosts_ = 0;
    std::size_t lastHaloSize_ = 0;
    bool haloBuilt_ = false;
    std::vector<std::vector<int>> sendIndex_; ///< per rank: owned indices in its halo
    std::vector<int> within_;                 ///< work array of buildHalo
};

template <class T> void ParticleExchange::updateHalo(std::vector<T>& field) const
{
    // values are sent as their bytes: scalars, flags, labels and Eigen's fixed-size vectors
    // (plain arrays of doubles, trivially destructible though not trivially copyable)
    static_assert(std::is_trivially_destructible_v<T> && std::is_standard_layout_v<T>);
    if (!haloBuilt_ || comm_.size() == 1) return;
    const auto received = comm_.exchange(packField(field.data(), sizeof(T)));
    field.resize(owned_ + ghosts_);
    std::size_t next = owned_;
    for (const auto& bytes : received)
    {
        const std::size_t count = bytes.size() / sizeof(T);
        if (count > 0) std::memcpy(static_cast<void*>(&field[next]), bytes.data(), bytes.size());
        next += count;
    }
}

} // namespace mps::parallel
