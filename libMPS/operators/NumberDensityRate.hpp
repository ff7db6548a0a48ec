#pragma once
// The rate of change of the number density (eq. 8) along the particles' motion, written with
// the derivative of the weight function [Khayyer & Gotoh 2009, Coastal Eng. 56:419]:
//   Dn_i/Dt = sum_j Dw_ij/Dt = sum_j dw/dr(|r_ij|) (r_ij . u_ij)/|r_ij|
//   r_ij = r_j - r_i, u_ij = u_j - u_i, d|r_ij|/dt = (r_ij . u_ij)/|r_ij|
// over every neighbour within the number-density radius, dummy particles included: the
// neighbours eq. 8 counts. Approaching particles (r_ij . u_ij < 0, dw/dr < 0) raise n.
// For the Koshizuka-Oka weight it is Khayyer & Gotoh's -sum_j re/|r_ij|^3 (r_ij . u_ij).

#include "kernel/Kernel.hpp"
#include "particles/ParticleSet.hpp"

namespace mps::operators {

/// Dn/Dt for every fluid and wall particle, with velocities u; dummy particles get 0.
void numberDensityRate(const ParticleSet& particles, const NeighbourList& list,
                       const kernel::WeightFunction& w, scalar re, const vectorField& u,
                       scalarField& rate);

} // namespace mps::operators
