#pragma once
// A region of system/createParticlesDict: a named part of the case that puts particles on the
// lattice (water, a tank, an obstacle). Each region type is a class of its own, registered
// under the word its `type` entry gives (fluidBox, tank, solidBox, surfaceSolid, cylinder, ...),
// so that a new shape is one file and createParticles -listModels lists every type.

#include "generation/Lattice.hpp"
#include "generation/ParticleGenerator.hpp"
#include "io/SelectionTable.hpp"

#include <filesystem>
#include <iosfwd>
#include <optional>

namespace mps::generation {

/// What every region is built with: the case's lattice, and the fluid's density and gravity
/// for a hydrostatic initial pressure.
struct RegionSetup
{
    Lattice lattice;
    scalar rho;
    scalar g;
    /// The case directory, for the surface files of constant/triSurface.
    std::filesystem::path caseDir;
    /// Where regions report what they read (a surface's size), if anywhere.
    std::ostream* log = nullptr;
};

/// An axis-aligned box [min, max], read from a region's min and max entries.
struct RegionBox
{
    Vector min, max;
};

/// The region's min and max, moved by its transform (a scale and a translation: a box is not
/// rotated) and onto the lattice: a FatalIOError if the box is empty in a direction, a warning
/// if a side is not a whole number of L0 (it is rounded) or min is not on a lattice line (it
/// is moved to the nearest).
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
    /// Check the region's size against the case's container (its box): a surface region
    /// says when it looks drawn in other units.
    virtual void checkScale(const RegionBox& /*container*/) const {}
    /// Write the surface the region was drawn from, as drawn, to <directory>/<name>.vtp (the
    /// surface regions; the directory is made); returns the file written, none for the others.
    virtual std::optional<std::filesystem::path> writeSurface(
        const std::filesystem::path& /*directory*/) const
    {
        return std::nullopt;
    }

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
