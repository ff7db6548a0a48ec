#include "freeSurface/NumberDensitySurface.hpp"

namespace mps::freeSurface {

void NumberDensitySurface::detect(const ParticleSet& particles, const NeighbourList&,
                                  const scalarField& n, std::vector<std::uint8_t>& surface) const
{
    const std::size_t size = particles.size();
    surface.resize(size);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < size; ++i)
        surface[i] = particles.hasPressure(i) && n[i] < beta_ * n0_;
}

} // namespace mps::freeSurface
