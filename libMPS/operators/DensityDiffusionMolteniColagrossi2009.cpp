#include "operators/DensityDiffusionMolteniColagrossi2009.hpp"

namespace mps::operators {

void densityDiffusion(const ParticleSet& particles, const NeighbourList& list,
                      const std::vector<scalar>& K, scalar c, const scalarField& rho,
                      const Vector& hydrostaticSlope, scalarField& D)
{
    const std::size_t size = particles.size();
    D.resize(size);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < size; ++i)
    {
        scalar sum = 0;
        if (particles.hasPressure(i))
            for (std::size_t k = list.begin(i); k < list.end(i); ++k)
            {
                const int j = list.index[k];
                if (!particles.hasPressure(j)) continue;
                // the dynamic part of the density difference: without the hydrostatic part the
                // one-sided sums at the free surface and the walls would drive a flux at rest
                const scalar hydrostatic =
                    hydrostaticSlope.dot(particles.position[j] - particles.position[i]);
                sum += K[k] * (rho[j] - rho[i] - hydrostatic);
            }
        D[i] = c * sum;
    }
}

} // namespace mps::operators
