#pragma once
// Free surface by number density: <n>*_i < beta n0   [Wu et al. 2014, eq. 15]

#include "freeSurface/FreeSurfaceDetector.hpp"

namespace mps::freeSurface {

/// The original MPS criterion; beta = 0.97 by default.
class NumberDensitySurface : public FreeSurfaceDetector
{
public:
    NumberDensitySurface(scalar beta, scalar n0) : beta_(beta), n0_(n0) {}
    word name() const override { return "numberDensity"; }
    void detect(const ParticleSet& particles, const NeighbourList& list, const scalarField& n,
                std::vector<std::uint8_t>& surface) const override;

private:
    scalar beta_;
    scalar n0_;
};

} // namespace mps::freeSurface
