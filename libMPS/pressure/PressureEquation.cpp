#include "pressure/PressureEquation.hpp"

#include <algorithm>
#include <numeric>

namespace mps::pressure {

PressureEquation::PressureEquation(const kernel::Kernel& kernel, scalar rho, scalar relaxation,
                                   bool clampNegative, LinearSolver& solver)
    : kernel_(kernel), rho_(rho), relaxation_(relaxation), clampNegative_(clampNegative),
      solver_(solver)
{
}

namespace {

int findRoot(std::vector<int>& parent, int a)
{
    while (parent[a] != a)
    {
        parent[a] = parent[parent[a]];
        a = parent[a];
    }
    return a;
}

} // namespace

void PressureEquation::numberUnknowns(const ParticleSet& particles, const NeighbourList& list,
                                      const std::vector<scalar>& w)
{
    const std::size_t n = particles.size();
    dirichlet_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        dirichlet_[i] = particles.hasPressure(i) && particles.freeSurface[i];

    // blocks of unknowns connected through the matrix; each must reach a Dirichlet particle
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<std::uint8_t> anchored(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!particles.hasPressure(i) || dirichlet_[i]) continue;
        for (std::size_t k = list.begin(i); k < list.end(i); ++k)
        {
            const int j = list.index[k];
            if (w[k] <= 0 || !particles.hasPressure(j)) continue;
            if (dirichlet_[j])
                anchored[i] = 1;
            else
                parent[findRoot(parent, static_cast<int>(i))] = findRoot(parent, j);
        }
    }
    std::vector<std::uint8_t> rootAnchored(n, 0);
    std::vector<int> lowest(n, -1);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!particles.hasPressure(i) || dirichlet_[i]) continue;
        const int root = findRoot(parent, static_cast<int>(i));
        if (anchored[i]) rootAnchored[root] = 1;
        if (lowest[root] < 0 || particles.numberDensity[i] < particles.numberDensity[lowest[root]])
            lowest[root] = static_cast<int>(i);
    }
    pinnedBlocks_ = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!particles.hasPressure(i) || dirichlet_[i]) continue;
        const int root = findRoot(parent, static_cast<int>(i));
        if (!rootAnchored[root] && lowest[root] >= 0)
        {
            dirichlet_[lowest[root]] = 1;
            rootAnchored[root] = 1;
            ++pinnedBlocks_;
        }
    }

    row_.assign(n, -1);
    particleOfRow_.clear();
    for (std::size_t i = 0; i < n; ++i)
        if (particles.hasPressure(i) && !dirichlet_[i])
        {
            row_[i] = static_cast<int>(particleOfRow_.size());
            particleOfRow_.push_back(static_cast<int>(i));
        }
}

void PressureEquation::assemble(const ParticleSet& particles, const NeighbourList& list,
                                const kernel::PairWeights& weights, scalar dt)
{
    const std::size_t rows = particleOfRow_.size();
    const std::vector<scalar>& w = weights.laplacian;
    const scalar coefficient =
        2.0 * kernel_.dimension() / (kernel_.lambda() * kernel_.n0Laplacian());
    const scalar n0 = kernel_.n0();

    triplets_.clear();
    b_.resize(static_cast<Eigen::Index>(rows));
    for (std::size_t r = 0; r < rows; ++r)
    {
        const int i = particleOfRow_[r];
        scalar diagonal = 0;
        for (std::size_t k = list.begin(i); k < list.end(i); ++k)
        {
            const int j = list.index[k];
            if (w[k] <= 0 || !particles.hasPressure(j)) continue;
            const scalar a = coefficient * w[k];
            diagonal += a;
            if (row_[j] >= 0) triplets_.emplace_back(static_cast<int>(r), row_[j], -a);
        }
        triplets_.emplace_back(static_cast<int>(r), static_cast<int>(r), diagonal);
        b_[static_cast<Eigen::Index>(r)] =
            relaxation_ * rho_ / (dt * dt) * (particles.numberDensity[i] - n0) / n0;
    }
    A_.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(rows));
    A_.setFromTriplets(triplets_.begin(), triplets_.end());
}

SolverPerformance PressureEquation::solve(ParticleSet& particles, const NeighbourList& list,
                                          const kernel::PairWeights& weights, scalar dt)
{
    numberUnknowns(particles, list, weights.laplacian);
    assemble(particles, list, weights, dt);

    const std::size_t rows = particleOfRow_.size();
    x_.resize(static_cast<Eigen::Index>(rows));
    for (std::size_t r = 0; r < rows; ++r)
        x_[static_cast<Eigen::Index>(r)] = particles.pressure[particleOfRow_[r]];

    SolverPerformance perf;
    if (rows > 0) perf = solver_.solve(A_, b_, x_);

    std::fill(particles.pressure.begin(), particles.pressure.end(), 0.0);
    for (std::size_t r = 0; r < rows; ++r)
    {
        const scalar p = x_[static_cast<Eigen::Index>(r)];
        particles.pressure[particleOfRow_[r]] = clampNegative_ ? std::max(p, 0.0) : p;
    }
    return perf;
}

} // namespace mps::pressure
