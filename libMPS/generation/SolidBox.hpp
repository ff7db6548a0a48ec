#pragma once
// Region type solidBox: a solid obstacle, its outer wallLayers wall particles and its inside
// dummy particles.

#include "generation/Region.hpp"

namespace mps::generation {

/// A solid filling [min, max].
class SolidBox : public Region
{
public:
    SolidBox(const io::Dictionary& dict, const word& name, const RegionSetup& setup);
    void addTo(ParticleGenerator& generator) const override;

private:
    RegionBox box_;
    int wallLayers_;
};

} // namespace mps::generation
