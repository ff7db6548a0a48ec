#include "generation/Tank.hpp"

namespace mps::generation {

namespace {
const bool added = regionTypes().add<Tank>("tank");
}

Tank::Tank(const io::Dictionary& dict, const word& name, const RegionSetup& setup)
    : Region(dict, name), box_(readBox(dict, name, setup)),
      openTop_(dict.getOrDefault<bool>("openTop", false)),
      wallLayers_(dict.getOrDefault<int>("wallLayers", 1)),
      dummyLayers_(dict.getOrDefault<int>("dummyLayers", 2))
{
    dict.checkKeywords({"type", "min", "max", "transform", "openTop", "wallLayers", "dummyLayers"});
    if (wallLayers_ < 1 || dummyLayers_ < 0)
        dict.fatal("a tank needs wallLayers >= 1 and dummyLayers >= 0", dict.line());
}

void Tank::addTo(ParticleGenerator& generator) const
{
    generator.addTank(name(), box_.min, box_.max, openTop_, wallLayers_, dummyLayers_);
}

} // namespace mps::generation
