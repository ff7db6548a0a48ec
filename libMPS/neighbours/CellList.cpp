#include "neighbours/CellList.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>

namespace mps {

void CellList::build(const ParticleSet& particles, scalar radius, NeighbourList& list)
{
    const std::size_t n = particles.size();
    list.radius = radius;
    Vector lo = Vector::Constant(std::numeric_limits<scalar>::max());
    Vector hi = Vector::Constant(std::numeric_limits<scalar>::lowest());
    for (std::size_t i = 0; i < n; ++i)
    {
        if (particles.type[i] == ParticleType::inactive) continue;
        lo = lo.cwiseMin(particles.position[i]);
        hi = hi.cwiseMax(particles.position[i]);
    }
    if (lo.x() > hi.x()) lo = hi = Vector::Zero();

    std::array<long, 3> cells{1, 1, 1};
    for (int d = 0; d < dimension_; ++d)
        cells[d] = static_cast<long>(std::floor((hi[d] - lo[d]) / radius)) + 1;
    const std::size_t nCells = static_cast<std::size_t>(cells[0] * cells[1] * cells[2]);
    const std::size_t none = nCells;

    auto cellCoordinate = [&](const Vector& r, int d) {
        return d < dimension_ ? std::clamp(static_cast<long>((r[d] - lo[d]) / radius), 0L,
                                           cells[d] - 1)
                              : 0L;
    };

    // counting sort of particles by cell
    cellOf_.resize(n);
    cellStart_.assign(nCells + 2, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (particles.type[i] == ParticleType::inactive)
        {
            cellOf_[i] = none;
            continue;
        }
        const Vector& r = particles.position[i];
        cellOf_[i] = static_cast<std::size_t>(
            (cellCoordinate(r, 2) * cells[1] + cellCoordinate(r, 1)) * cells[0] +
            cellCoordinate(r, 0));
        ++cellStart_[cellOf_[i] + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c) cellStart_[c + 1] += cellStart_[c];
    sorted_.resize(cellStart_[nCells]);
    {
        std::vector<std::size_t> fill(cellStart_.begin(), cellStart_.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
            if (cellOf_[i] != none) sorted_[fill[cellOf_[i]]++] = static_cast<int>(i);
    }

    const scalar radius2 = radius * radius;
    const long zReach = dimension_ == 3 ? 1 : 0;

    // visit the particles within radius of particle i, in cell order
    auto forEachNeighbour = [&](std::size_t i, auto&& visit) {
        const Vector& ri = particles.position[i];
        const long cx = cellCoordinate(ri, 0), cy = cellCoordinate(ri, 1),
                   cz = cellCoordinate(ri, 2);
        for (long z = std::max(0L, cz - zReach); z <= std::min(cells[2] - 1, cz + zReach); ++z)
            for (long y = std::max(0L, cy - 1); y <= std::min(cells[1] - 1, cy + 1); ++y)
                for (long x = std::max(0L, cx - 1); x <= std::min(cells[0] - 1, cx + 1); ++x)
                {
                    const std::size_t c = static_cast<std::size_t>((z * cells[1] + y) * cells[0] + x);
                    for (std::size_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k)
                    {
                        const int j = sorted_[k];
                        if (static_cast<std::size_t>(j) == i) continue;
                        const scalar r2 = (particles.position[j] - ri).squaredNorm();
                        if (r2 < radius2) visit(j, r2);
                    }
                }
    };
    auto wanted = [&](std::size_t i) { return particles.hasPressure(i); };

    // two passes (count, then fill) keep the result independent of the thread count
    count_.assign(n, 0);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!wanted(i)) continue;
        std::size_t c = 0;
        forEachNeighbour(i, [&](int, scalar) { ++c; });
        count_[i] = c;
    }
    list.offset.resize(n + 1);
    list.offset[0] = 0;
    for (std::size_t i = 0; i < n; ++i) list.offset[i + 1] = list.offset[i] + count_[i];
    list.index.resize(list.offset[n]);
    list.distance.resize(list.offset[n]);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!wanted(i)) continue;
        std::size_t k = list.offset[i];
        forEachNeighbour(i, [&](int j, scalar r2) {
            list.index[k] = j;
            list.distance[k] = std::sqrt(r2);
            ++k;
        });
    }
}

} // namespace mps
