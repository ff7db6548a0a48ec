#pragma once
// The density-diffusion term of a weakly compressible scheme, after Molteni & Colagrossi 2009
// (Comput. Phys. Commun. 180:861, the "delta-SPH" diffusive term) written with the MPS Laplacian
// as in the delta-MPS of Jandaghian & Shakibaeinia 2020 (Comput. Methods Appl. Mech. Eng.
// 360:112771), and with the hydrostatic part of the density taken out (Fourtakas et al. 2019,
// Comput. Fluids 190:346, their dynamic density, linearised), so that a fluid at rest is left at
// rest:
//   D_i = c sum_j K_ij [ (rho_j - rho_i) - (rho0/c0^2) g . (r_j - r_i) ]
// K_ij, c: the Laplacian model's pair weights and coefficient (eq. 10 by default:
// K = w, c = 2d/(lambda n0)); j: fluid and wall neighbours; rows: fluid and wall particles.
// rho0 g/c0^2 is the gradient of the hydrostatic density rho0 + p_h/c0^2 (p_h = rho0 g.(r - r_s),
// the Tait equation linearised at rho0). The scheme adds delta c0 re D_i to Drho_i/Dt.
// For a uniform density and no gravity, and for the hydrostatic density, D = 0 at every
// particle, whatever the neighbourhood.

#include "kernel/Kernel.hpp"
#include "particles/ParticleSet.hpp"

namespace mps::operators {

/// D_i for every fluid and wall particle (0 for the others); hydrostaticSlope = rho0 g / c0^2.
void densityDiffusion(const ParticleSet& particles, const NeighbourList& list,
                      const std::vector<scalar>& K, scalar c, const scalarField& rho,
                      const Vector& hydrostaticSlope, scalarField& D);

} // namespace mps::operators
