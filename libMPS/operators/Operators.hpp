#pragma once
// The MPS particle-interaction models [Wu et al. 2014, §3.1], on a neighbour list with its
// pair weights. Sums run over neighbours j of i; gradient and Laplacian take fluid and wall
// neighbours only (dummy particles count towards number density alone).
//   <n>_i        = sum_j w_ij                                                       (eq. 8)
//   <grad phi>_i = d/n0 sum_j (phi_j - phihat_i) (r_j - r_i)/|r_j - r_i|^2 w_ij     (eq. 9)
//                  phihat_i = min(phi_i, phi_j) over those neighbours
//   <lap phi>_i  = 2d/(lambda n0) sum_j (phi_j - phi_i) w_ij                        (eq. 10)
//   <div u>_i    = d/n0 sum_j (u_j - u_i).(r_j - r_i)/|r_j - r_i|^2 w_ij
//                  (the divergence counterpart of eq. 9, for the mixed PPE source)
// Eq. 10 is printed with a minus sign and n in place of n0; the form above is Koshizuka &
// Oka's (1996), which the paper cites (see docs/method.md).

#include "kernel/Kernel.hpp"
#include "particles/ParticleSet.hpp"

namespace mps::operators {

/// eq. (8) for every fluid and wall particle; dummy particles get 0.
void numberDensity(const ParticleSet& particles, const NeighbourList& list,
                   const std::vector<scalar>& w, scalarField& n);

/// Whether neighbour j takes part in eq. (9): fluid and wall particles, and with withDummies
/// the dummy particles too (their pressure set by a wall-pressure model).
bool inGradient(const ParticleSet& particles, std::size_t j, bool withDummies);

/// phihat_i of eq. (9): the minimum of phi over i and its neighbours in the gradient (w_ij > 0).
scalar neighbourhoodMinimum(const ParticleSet& particles, const NeighbourList& list,
                            const std::vector<scalar>& w, const scalarField& phi, std::size_t i,
                            bool withDummies = false);

/// The sum of eq. (9) for particle i: sum_j (phi_j - reference) (r_j - r_i)/|r_j - r_i|^2 w_ij
/// over its neighbours in the gradient (w_ij > 0).
Vector gradientSum(const ParticleSet& particles, const NeighbourList& list,
                   const std::vector<scalar>& w, const scalarField& phi, std::size_t i,
                   scalar reference, bool withDummies = false);

/// eq. (9) with phihat the neighbourhood minimum, for every fluid particle; withDummies
/// takes the dummy particles as neighbours too (their pressure set by a wall-pressure model).
void gradient(const ParticleSet& particles, const NeighbourList& list,
              const std::vector<scalar>& w, const scalarField& phi, scalar n0, int dimension,
              vectorField& grad, bool withDummies = false);

/// The divergence of a vector field, for every fluid and wall particle; withDummies takes the
/// dummy particles as neighbours too (as gradient does).
void divergence(const ParticleSet& particles, const NeighbourList& list,
                const std::vector<scalar>& w, const vectorField& u, scalar n0, int dimension,
                scalarField& div, bool withDummies = false);

/// c sum_j K_ij (phi_j - phi_i) over fluid and wall neighbours, for every fluid and wall
/// particle: a Laplacian model given by its pair weights K (one per pair of list) and its
/// coefficient c. Eq. (10) is K = w, c = 2d/(lambda n0).
void pairLaplacian(const ParticleSet& particles, const NeighbourList& list,
                   const std::vector<scalar>& K, scalar c, const scalarField& phi,
                   scalarField& lap);

/// The same of a vector field (the viscous term), for every fluid particle.
void pairLaplacian(const ParticleSet& particles, const NeighbourList& list,
                   const std::vector<scalar>& K, scalar c, const vectorField& phi,
                   vectorField& lap);

/// eq. (10) of a scalar field, for every fluid and wall particle.
void laplacian(const ParticleSet& particles, const NeighbourList& list,
               const std::vector<scalar>& w, const scalarField& phi, scalar n0, scalar lambda,
               int dimension, scalarField& lap);

/// eq. (10) of a vector field (the viscous term), for every fluid particle.
void laplacian(const ParticleSet& particles, const NeighbourList& list,
               const std::vector<scalar>& w, const vectorField& phi, scalar n0, scalar lambda,
               int dimension, vectorField& lap);

} // namespace mps::operators
