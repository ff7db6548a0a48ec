#pragma once
// Free-surface detection: flags the fluid and wall particles on which p = 0 is imposed.

#include "io/Dictionary.hpp"
#include "kernel/Kernel.hpp"
#include "particles/ParticleSet.hpp"

#include <cstdint>
#include <memory>

namespace mps::freeSurface {

/// Decides which particles are on the free surface.
class FreeSurfaceDetector
{
public:
    virtual ~FreeSurfaceDetector() = default;
    virtual word name() const = 0;

    /// Set surface[i] for every fluid and wall particle (dummy and inactive get 0); n is the
    /// number density at the predicted positions.
    virtual void detect(const ParticleSet& particles, const NeighbourList& list,
                        const scalarField& n, std::vector<std::uint8_t>& surface) const = 0;

    /// Select from a freeSurface { method ...; <method>Coeffs { } } dictionary.
    static std::unique_ptr<FreeSurfaceDetector> New(const io::Dictionary& dict,
                                                    const kernel::Kernel& kernel);
};

} // namespace mps::freeSurface
