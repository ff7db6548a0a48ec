#pragma once
// The particles as a structure of arrays: one contiguous array per quantity.

#include "core/Types.hpp"

#include <cstdint>
#include <string>

namespace mps {

/// What a particle is. Fluid moves; wall particles take part in the pressure equation but do
/// not move; dummy particles (the outer wall layers) only count towards number density;
/// inactive particles have left the domain and take part in nothing.
enum class ParticleType : std::int8_t
{
    fluid = 0,
    wall = 1,
    dummy = 2,
    inactive = 3
};

/// Name of a type as written in logs: fluid, wall, dummy, inactive.
std::string typeName(ParticleType type);

/// Every per-particle quantity the method needs, indexed by particle.
struct ParticleSet
{
    vectorField position;          ///< r [m]
    vectorField velocity;          ///< v [m/s]
    scalarField pressure;          ///< p [Pa]
    scalarField numberDensity;     ///< n, eq. (8)
    scalarField density;           ///< rho [kg/m^3] of the weakly compressible scheme (0: not used)
    std::vector<std::uint8_t> freeSurface; ///< 1 where the particle is on the free surface
    std::vector<ParticleType> type;
    labelField id;                 ///< permanent identity, kept through reordering and restart

    std::size_t size() const { return position.size(); }
    void resize(std::size_t n);
    /// Append one particle at rest with zero pressure.
    void add(const Vector& r, ParticleType t, label particleId);
    label count(ParticleType t) const;
    /// Whether any particle carries a density (the weakly compressible scheme's state).
    bool hasDensity() const;

    /// Reorder: particle k becomes the old particle order[k]. scratch holds the old arrays
    /// afterwards (kept by the caller so that reordering does not allocate).
    void permute(const std::vector<int>& order, ParticleSet& scratch);
    bool isFluid(std::size_t i) const { return type[i] == ParticleType::fluid; }
    /// Fluid and wall particles: those whose pressure is solved for.
    bool hasPressure(std::size_t i) const
    {
        return type[i] == ParticleType::fluid || type[i] == ParticleType::wall;
    }
};

} // namespace mps
