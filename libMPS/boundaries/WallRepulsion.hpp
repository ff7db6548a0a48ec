#pragma once
// Repulsive wall force [Wu et al. 2014, eq. 16, after Monaghan 1994], per unit mass, on a
// fluid particle i from each wall particle j closer than r0:
//   f = D [ (r0/r)^P1 - (r0/r)^P2 ] (r_i - r_j) / r^2        (r < r0)
// with D = 5 g H (H the water column height), P1 = 4, P2 = 2, r0 = L0. The printed
// eq. 16 reads "(r > r0)" and "r/2"; the force of Monaghan's paper, which it cites, acts
// inside r0 and along r/r^2 (docs/method.md).

#include "io/Dictionary.hpp"
#include "neighbours/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

namespace mps::boundaries {

/// Adds the repulsive acceleration to fluid particles near wall particles.
class WallRepulsion
{
public:
    /// From a wallRepulsion { enabled; H; D; r0; P1; P2; } dictionary (r0 in units of L0).
    WallRepulsion(const io::Dictionary& dict, scalar gravity, scalar L0);

    bool enabled() const { return enabled_; }
    scalar D() const { return D_; }
    scalar r0() const { return r0_; }
    /// acceleration[i] += f for every fluid i (list must reach at least r0).
    void addTo(const ParticleSet& particles, const NeighbourList& list,
               vectorField& acceleration) const;

private:
    bool enabled_;
    scalar D_;
    scalar r0_;
    scalar P1_;
    scalar P2_;
};

} // namespace mps::boundaries
