#pragma once
// A region of system/createParticlesDict: a named part of the case that puts particles on the
// lattice (water, a tank, an obstacle). Each region type is a class of its own, registered
// under the word its `type` entry gives (fluidBox, tank, solidBox), so that a new shape is one
// file and createParticles -listModels lists every type.

#include "generation/ParticleGenerator.hpp"
#include "io/SelectionTable.hpp"

#include <optional>

namespace mps::generation {

/// What every region is built with: the lattice, and the fluid's density and gravity for a
/// hydrostatic initial pressure.
struct RegionSetup
{
    scalar L0;
    int dimension;
    scalar rho;
    scalar g;
};

/// An axis-aligned box [min, max], read from a region's min and max entries.
struct RegionBox
{
    Vector min, max;
};

/// The region's min and max: a FatalIOError if the box is empty in a direction, a warning if
/// a side is not a whole number of L0 (it is rounded).
RegionBox readBox(const io::Dictionary& dict, const word& name, const RegionSetup& setup);

/// A region: adds its particles to the generator.
class Region
{
public:
    Region(const io::Dictionary& dict, word name) : dict_(dict), name_(std::move(name)) {}
    virtual ~Region() = default;

    /// Candidate particles of the region (overlaps are resolved by the generator).
    virtual void addTo(ParticleGenerator& generator) const = 0;
    /// The box fluid must start inside, for a container (a tank); none for the others.
    virtual std::optional<RegionBox> container() const { return std::nullopt; }
    /// The box the region fills with fluid; none for a boundary.
    virtual std::optional<RegionBox> fluid() const { return std::nullopt; }

    const io::Dictionary& dict() const { return dict_; }
    const word& name() const { return name_; }

private:
    const io::Dictionary& dict_;
    word name_;
};

/// The region types, by the word of their `type` entry.
using RegionTable = io::SelectionTable<Region, const word&, const RegionSetup&>;
RegionTable& regionTypes();

} // namespace mps::generation
