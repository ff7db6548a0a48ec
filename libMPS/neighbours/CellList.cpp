#include "neighbours/CellList.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mps {

namespace {

/// How many cells a search reaches on each side: cells are radius / searchReach wide.
constexpr long searchReach = 2;

long cellCoordinate(const Vector& r, int d, int dimension, const Vector& lo, scalar radius,
                    const std::array<long, 3>& cells)
{
    return d < dimension
               ? std::clamp(static_cast<long>((r[d] - lo[d]) / radius), 0L, cells[d] - 1)
               : 0L;
}

} // namespace

void CellList::bin(const ParticleSet& particles, scalar radius)
{
    const std::size_t n = particles.size();
    Vector lo = Vector::Constant(std::numeric_limits<scalar>::max());
    Vector hi = Vector::Constant(std::numeric_limits<scalar>::lowest());
    for (std::size_t i = 0; i < n; ++i)
    {
        if (particles.type[i] == ParticleType::inactive) continue;
        lo = lo.cwiseMin(particles.position[i]);
        hi = hi.cwiseMax(particles.position[i]);
    }
    if (lo.x() > hi.x()) lo = hi = Vector::Zero();
    lo_ = lo;
    cells_ = {1, 1, 1};
    for (int d = 0; d < dimension_; ++d)
        cells_[d] = static_cast<long>(std::floor((hi[d] - lo[d]) / radius)) + 1;
    nCells_ = static_cast<std::size_t>(cells_[0] * cells_[1] * cells_[2]);
    const std::size_t none = nCells_;

    // counting sort of particles by cell
    cellOf_.resize(n);
    cellStart_.assign(nCells_ + 2, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (particles.type[i] == ParticleType::inactive)
        {
            cellOf_[i] = none;
            continue;
        }
        const Vector& r = particles.position[i];
        auto coordinate = [&](int d) {
            return cellCoordinate(r, d, dimension_, lo_, radius, cells_);
        };
        cellOf_[i] = static_cast<std::size_t>(
            (coordinate(2) * cells_[1] + coordinate(1)) * cells_[0] + coordinate(0));
        ++cellStart_[cellOf_[i] + 1];
    }
    for (std::size_t c = 0; c < nCells_; ++c) cellStart_[c + 1] += cellStart_[c];
    sorted_.resize(cellStart_[nCells_]);
    fill_.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
        if (cellOf_[i] != none) sorted_[fill_[cellOf_[i]]++] = static_cast<int>(i);
}

void CellList::cellOrder(const ParticleSet& particles, scalar radius, std::vector<int>& order)
{
    // the cells of build(): a row of the neighbour list then runs nearly in index order
    bin(particles, radius / searchReach);
    order.assign(sorted_.begin(), sorted_.end());
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (particles.type[i] == ParticleType::inactive) order.push_back(static_cast<int>(i));
}

void CellList::build(const ParticleSet& particles, scalar radius, NeighbourList& list)
{
    // cells of half the radius: the 5 x 5 cells around a particle cover 6.25 r^2 against the
    // 9 r^2 of 3 x 3 cells of side r (in 3-D 15.6 r^3 against 27 r^3), so fewer particles are
    // tested for each one found
    constexpr long reach = searchReach;
    const scalar cell = radius / reach;
    bin(particles, cell);
    const std::size_t n = particles.size();
    list.radius = radius;
    const scalar radius2 = radius * radius;
    const long zReach = dimension_ == 3 ? reach : 0;
    // visit the particles within radius of particle i, in cell order
    auto forEachNeighbour = [&](std::size_t i, auto&& visit) {
        const Vector& ri = particles.position[i];
        auto coordinate = [&](int d) {
            return cellCoordinate(ri, d, dimension_, lo_, cell, cells_);
        };
        const long cx = coordinate(0), cy = coordinate(1), cz = coordinate(2);
        for (long z = std::max(0L, cz - zReach); z <= std::min(cells_[2] - 1, cz + zReach); ++z)
            for (long y = std::max(0L, cy - reach); y <= std::min(cells_[1] - 1, cy + reach); ++y)
            {
                // the cells of a row are contiguous in sorted_
                const long x0 = std::max(0L, cx - reach), x1 = std::min(cells_[0] - 1, cx + reach);
                const std::size_t row = static_cast<std::size_t>((z * cells_[1] + y) * cells_[0]);
                for (std::size_t k = cellStart_[row + x0]; k < cellStart_[row + x1 + 1]; ++k)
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
    list.setRowSizes(count_);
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
