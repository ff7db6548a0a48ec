#pragma once
// Which particles each region of createParticlesDict made, by their permanent ids: written by
// createParticles to constant/particleRegions, read by what acts on a region by name (the
// forces function object; moving walls). createParticles numbers a region's wall, dummy and
// fluid particles consecutively, so each is a range of ids; ids do not change in a run
// (reordering, restarts and decomposition keep them).
//
//     regions { box { type solidBox; wall (0 332); dummy (16014 208); fluid (0 0); } ... }
//
// (each range: its first id and its count).

#include "io/Case.hpp"
#include "particles/ParticleSet.hpp"

#include <array>
#include <vector>

namespace mps::generation {

/// First id and count of a region's wall, dummy and fluid particles.
struct ParticleIds
{
    std::array<label, 3> first{0, 0, 0}, count{0, 0, 0};  ///< by ParticleType wall 0, dummy 1, fluid 2

    /// The particle of that type numbered id was kept.
    void note(ParticleType type, label id);
    bool contains(ParticleType type, label id) const;
};

struct ParticleRegion
{
    word name, type;
    ParticleIds ids;
    /// Where createParticles found another boundary region drawing at this one's sites (not
    /// written to constant/particleRegions).
    struct SharedSites
    {
        word region;
        label count;
        Vector first;
    };
    std::vector<SharedSites> sharedSites;
};

/// constant/particleRegions, as createParticles writes it.
void writeParticleRegions(const io::Case& caseDir, const std::vector<ParticleRegion>& regions);
/// The regions of constant/particleRegions (a FatalError naming the file if it is missing:
/// createParticles writes it).
std::vector<ParticleRegion> readParticleRegions(const io::Case& caseDir);

} // namespace mps::generation
