#pragma once
// Region type fluidBox: fluid filling a box, at rest or with a velocity, its pressure zero or
// hydrostatic below the box's top.

#include "generation/Region.hpp"

namespace mps::generation {

/// Fluid particles on every lattice site of [min, max].
class FluidBox : public Region
{
public:
    FluidBox(const io::Dictionary& dict, const word& name, const RegionSetup& setup);
    void addTo(ParticleGenerator& generator) const override;
    std::optional<RegionBox> fluid() const override { return box_; }

private:
    RegionBox box_;
    Vector velocity_;
    bool hydrostatic_;
    scalar rho_, g_;
};

} // namespace mps::generation
