#pragma once
// Region type tank: walls around a box, wallLayers of wall particles and dummyLayers of dummy
// particles behind them, open at the top or closed.

#include "generation/Region.hpp"

namespace mps::generation {

/// The walls of the box [min, max]; fluid regions must start inside it.
class Tank : public Region
{
public:
    Tank(const io::Dictionary& dict, const word& name, const RegionSetup& setup);
    void addTo(ParticleGenerator& generator) const override;
    std::optional<RegionBox> container() const override { return box_; }

private:
    RegionBox box_;
    bool openTop_;
    int wallLayers_, dummyLayers_;
};

} // namespace mps::generation
