#include "generation/FluidBox.hpp"

namespace mps::generation {

namespace {
const bool added = regionTypes().add<FluidBox>("fluidBox");
}

FluidBox::FluidBox(const io::Dictionary& dict, const word& name, const RegionSetup& setup)
    : Region(dict, name), box_(readBox(dict, name, setup)),
      velocity_(dict.getOrDefault<Vector>("velocity", Vector::Zero())),
      hydrostatic_(dict.getOrDefault<bool>("hydrostaticPressure", false)), rho_(setup.rho),
      g_(setup.g)
{
    dict.checkKeywords({"type", "min", "max", "transform", "velocity", "hydrostaticPressure"});
}

void FluidBox::addTo(ParticleGenerator& generator) const
{
    generator.addFluidBox(name(), box_.min, box_.max, velocity_, hydrostatic_, rho_, g_);
}

} // namespace mps::generation
