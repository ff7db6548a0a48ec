#include "generation/SolidBox.hpp"

namespace mps::generation {

namespace {
const bool added = regionTypes().add<SolidBox>("solidBox");
}

SolidBox::SolidBox(const io::Dictionary& dict, const word& name, const RegionSetup& setup)
    : Region(dict, name), box_(readBox(dict, name, setup)),
      wallLayers_(dict.getOrDefault<int>("wallLayers", 1))
{
    dict.checkKeywords({"type", "min", "max", "transform", "wallLayers"});
}

void SolidBox::addTo(ParticleGenerator& generator) const
{
    generator.addSolidBox(name(), box_.min, box_.max, wallLayers_);
}

} // namespace mps::generation
