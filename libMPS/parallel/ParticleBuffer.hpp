#pragma once
// A particle as the ranks of a parallel run send it: every field of ParticleSet (position,
// velocity, pressure, number density, density, surface flag, type, id) as one fixed-size record.

#include "particles/ParticleSet.hpp"

#include <vector>

namespace mps::parallel {

/// Append particle i of particles to bytes.
void packParticle(const ParticleSet& particles, std::size_t i, std::vector<char>& bytes);
/// Append the particles of each buffer to particles, buffer by buffer, in their order.
void unpackParticles(const std::vector<std::vector<char>>& buffers, ParticleSet& particles);

} // namespace mps::parallel
