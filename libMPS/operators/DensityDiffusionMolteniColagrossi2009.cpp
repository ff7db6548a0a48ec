#include "operators/DensityDiffusionMolteniColagrossi2009.hpp"

#include "operators/Operators.hpp"

namespace mps::operators {

void densityDiffusion(const ParticleSet& particles, const NeighbourList& list,
                      const std::vector<scalar>& K, scalar c, const scalarField& rho,
                      const Vector& hydrostaticSlope, scalarField& D)
{
    // (rho_j - rho_i) - s.(r_j - r_i) is the difference of the dynamic density rho - s.r: the
    // Laplacian model's pair sum of it, without the hydrostatic part the one-sided sums at the
    // free surface and the walls would drive a flux at rest
    const std::size_t size = particles.size();
    scalarField dynamic(size);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < size; ++i)
        dynamic[i] = rho[i] - hydrostaticSlope.dot(particles.position[i]);
    pairLaplacian(particles, list, K, c, dynamic, D);
}

} // namespace mps::operators
