#pragma once
// Initial particle arrangements on the case's lattice (generation/Lattice.hpp): regions add
// candidate particles at lattice sites, and the generator resolves overlaps between them.

#include "generation/Lattice.hpp"
#include "generation/ParticleRegions.hpp"
#include "io/Dictionary.hpp"
#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <iosfwd>

namespace mps::generation {

/// How many particles of each type one region made, and how it meets other regions.
struct RegionCount
{
    word name;
    word type;
    label fluid = 0, wall = 0, dummy = 0;
    /// Its boundary particles are an obstacle (solidBox, surfaceSolid, a solid shape), not a
    /// container's walls.
    bool solid = false;
    /// Its fluid fills what the solids leave free (fluidBox, surfaceFluid below a fillLevel);
    /// the fluid of any other region must not overlap a solid.
    bool fillsAroundSolids = false;
    /// After build(): the ids of the particles kept, first .. first + count - 1 for each type
    /// (build() numbers a region's wall, dummy and fluid particles consecutively).
    ParticleIds kept{};
};

/// Fluid particles of a region that may not overlap solids, at sites of a solid region.
struct SolidOverlap
{
    std::size_t fluidRegion, solidRegion;
    label count = 0;
    Vector first;  ///< the position of the first of them
};

/// Two boundary regions that drew particles at the same lattice sites (the first region's kept).
struct BoundaryOverlap
{
    std::size_t keptRegion, lostRegion;
    label count = 0;
    Vector first;  ///< the position of the first of them
};

/// Collects regions, then resolves overlaps: boundary particles win over fluid, and of two
/// boundary particles at one lattice site the first (a wall before a dummy) is kept.
class ParticleGenerator
{
public:
    explicit ParticleGenerator(const Lattice& lattice);
    /// On the lattice of origin (0 0 0).
    ParticleGenerator(scalar L0, int dimension);

    const Lattice& lattice() const { return lattice_; }

    /// Start a region: the particles added next count towards it.
    void beginRegion(RegionCount region);
    /// A candidate particle at site m of the current region.
    void add(const SiteIndex& m, ParticleType type, const Vector& velocity = Vector::Zero(),
             scalar pressure = 0);

    /// Fluid filling [min, max] (min on a lattice line); with hydrostatic,
    /// p = rho |g| (max - r) along the vertical (y in 2-D, z in 3-D: core/Vertical.hpp).
    void addFluidBox(const word& name, const Vector& min, const Vector& max,
                     const Vector& velocity, bool hydrostatic, scalar rho, scalar g);
    /// Walls around the box [min, max]: wallLayers of wall, then dummyLayers of dummy
    /// particles outside it; openTop leaves out the top (+y) side.
    void addTank(const word& name, const Vector& min, const Vector& max, bool openTop,
                 int wallLayers, int dummyLayers);
    /// A solid box: its outer wallLayers are wall particles, its inside dummy.
    void addSolidBox(const word& name, const Vector& min, const Vector& max, int wallLayers);

    /// The particles with overlaps removed, ids 0..N-1.
    ParticleSet build();
    const std::vector<RegionCount>& counts() const { return regions_; }
    label removedFluid() const { return removedFluid_; }
    label removedBoundary() const { return removedBoundary_; }
    /// Found by build(): per pair of regions, fluid that may not overlap a solid but does.
    const std::vector<SolidOverlap>& solidOverlaps() const { return solidOverlaps_; }
    /// Found by build(): per pair of boundary regions, the sites both drew.
    const std::vector<BoundaryOverlap>& boundaryOverlaps() const { return boundaryOverlaps_; }

private:
    /// The first site of a box whose min is on a lattice line, and its sites per direction.
    SiteIndex firstSite(const Vector& min) const;
    std::array<long, 3> cellCount(const Vector& min, const Vector& max) const;

    struct Candidate
    {
        SiteIndex site;
        ParticleType type;
        std::size_t region;
        Vector velocity;
        scalar pressure;
    };

    Lattice lattice_;
    std::vector<Candidate> candidates_;
    std::vector<RegionCount> regions_;
    label removedFluid_ = 0;
    label removedBoundary_ = 0;
    std::vector<SolidOverlap> solidOverlaps_;
    std::vector<BoundaryOverlap> boundaryOverlaps_;
};

/// Build the particles of a createParticlesDict (its regions { } dictionary and the
/// latticeOrigin); errors name the region and keyword. With a surfaceDirectory (createParticles:
/// the case's VTK/surfaces), it is emptied and each surface region's surface written to it as
/// drawn (<region>.vtp: moved by its transform, in 2-D the cut), once the particles are made.
/// With made, the ids of each region's particles are appended to it.
ParticleSet generateParticles(const io::Dictionary& dict, scalar L0, int dimension, scalar rho,
                              const Vector& g, std::ostream& log,
                              const std::filesystem::path& surfaceDirectory = {},
                              std::vector<ParticleRegion>* made = nullptr);

} // namespace mps::generation
