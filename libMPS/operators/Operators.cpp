#include "operators/Operators.hpp"

#include <algorithm>

namespace mps::operators {

void numberDensity(const ParticleSet& particles, const NeighbourList& list,
                   const std::vector<scalar>& w, scalarField& n)
{
    const std::size_t size = particles.size();
    n.resize(size);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < size; ++i)
    {
        scalar sum = 0;
        for (std::size_t k = list.begin(i); k < list.end(i); ++k) sum += w[k];
        n[i] = sum;
    }
}

bool inGradient(const ParticleSet& particles, std::size_t j, bool withDummies)
{
    return particles.hasPressure(j) || (withDummies && particles.type[j] == ParticleType::dummy);
}

scalar neighbourhoodMinimum(const ParticleSet& particles, const NeighbourList& list,
                            const std::vector<scalar>& w, const scalarField& phi, std::size_t i,
                            bool withDummies)
{
    scalar phiHat = phi[i];
    for (std::size_t k = list.begin(i); k < list.end(i); ++k)
    {
        const int j = list.index[k];
        if (w[k] > 0 && inGradient(particles, j, withDummies)) phiHat = std::min(phiHat, phi[j]);
    }
    return phiHat;
}

Vector gradientSum(const ParticleSet& particles, const NeighbourList& list,
                   const std::vector<scalar>& w, const scalarField& phi, std::size_t i,
                   scalar reference, bool withDummies)
{
    Vector sum = Vector::Zero();
    for (std::size_t k = list.begin(i); k < list.end(i); ++k)
    {
        const int j = list.index[k];
        if (w[k] <= 0 || !inGradient(particles, j, withDummies)) continue;
        const Vector rij = particles.position[j] - particles.position[i];
        const scalar r2 = list.distance[k] * list.distance[k];
        // the rounding of this product is that of the runs the tutorials report: a dam
        // break is chaotic, and another order changes their numbers (damBreak README)
        sum += (phi[j] - reference) * w[k] / r2 * rij;
    }
    return sum;
}

void gradient(const ParticleSet& particles, const NeighbourList& list,
              const std::vector<scalar>& w, const scalarField& phi, scalar n0, int dimension,
              vectorField& grad, bool withDummies)
{
    const std::size_t size = particles.size();
    grad.resize(size);
    const scalar coefficient = dimension / n0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < size; ++i)
    {
        grad[i].setZero();
        if (!particles.isFluid(i)) continue;
        const scalar phiHat = neighbourhoodMinimum(particles, list, w, phi, i, withDummies);
        grad[i] = coefficient * gradientSum(particles, list, w, phi, i, phiHat, withDummies);
    }
}

void divergence(const ParticleSet& particles, const NeighbourList& list,
                const std::vector<scalar>& w, const vectorField& u, scalar n0, int dimension,
                scalarField& div, bool withDummies)
{
    const std::size_t size = particles.size();
    div.resize(size);
    const scalar coefficient = dimension / n0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < size; ++i)
    {
        scalar sum = 0;
        if (particles.hasPressure(i))
            for (std::size_t k = list.begin(i); k < list.end(i); ++k)
            {
                const int j = list.index[k];
                if (w[k] <= 0 || !inGradient(particles, j, withDummies)) continue;
                const Vector rij = particles.position[j] - particles.position[i];
                const scalar r2 = list.distance[k] * list.distance[k];
                sum += (u[j] - u[i]).dot(rij) * w[k] / r2;
            }
        div[i] = coefficient * sum;
    }
}

namespace {

/// c sum_j K_ij (phi_j - phi_i) over fluid and wall neighbours, for the particles rowWanted
/// selects.
template <class Field>
void pairLaplacianOf(const ParticleSet& particles, const NeighbourList& list,
                     const std::vector<scalar>& K, scalar c, const Field& phi,
                     bool (ParticleSet::*rowWanted)(std::size_t) const, Field& lap)
{
    using Value = typename Field::value_type;
    const std::size_t size = particles.size();
    lap.resize(size);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < size; ++i)
    {
        Value sum = phi[i] * 0.0; // zero of the field's type (scalar or vector)
        if ((particles.*rowWanted)(i))
            for (std::size_t k = list.begin(i); k < list.end(i); ++k)
            {
                const int j = list.index[k];
                if (particles.hasPressure(j)) sum += (phi[j] - phi[i]) * K[k];
            }
        lap[i] = c * sum;
    }
}

/// 2d/(lambda n0), the coefficient of eq. (10).
scalar koshizukaOkaCoefficient(scalar n0, scalar lambda, int dimension)
{
    return 2.0 * dimension / (lambda * n0);
}

} // namespace

void pairLaplacian(const ParticleSet& particles, const NeighbourList& list,
                   const std::vector<scalar>& K, scalar c, const scalarField& phi,
                   scalarField& lap)
{
    pairLaplacianOf(particles, list, K, c, phi, &ParticleSet::hasPressure, lap);
}

void pairLaplacian(const ParticleSet& particles, const NeighbourList& list,
                   const std::vector<scalar>& K, scalar c, const vectorField& phi,
                   vectorField& lap)
{
    pairLaplacianOf(particles, list, K, c, phi, &ParticleSet::isFluid, lap);
}

void laplacian(const ParticleSet& particles, const NeighbourList& list,
               const std::vector<scalar>& w, const scalarField& phi, scalar n0, scalar lambda,
               int dimension, scalarField& lap)
{
    pairLaplacian(particles, list, w, koshizukaOkaCoefficient(n0, lambda, dimension), phi, lap);
}

void laplacian(const ParticleSet& particles, const NeighbourList& list,
               const std::vector<scalar>& w, const vectorField& phi, scalar n0, scalar lambda,
               int dimension, vectorField& lap)
{
    pairLaplacian(particles, list, w, koshizukaOkaCoefficient(n0, lambda, dimension), phi, lap);
}

} // namespace mps::operators
