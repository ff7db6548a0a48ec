#pragma once
// Cell-linked-list neighbour search: particles are binned into cells as wide as the search
// radius, so each particle's neighbours are in its own and the adjacent cells.

#include "neighbours/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

namespace mps {

/// Builds neighbour lists; its work arrays are kept between calls (no per-step allocation
/// once sizes settle).
class CellList
{
public:
    explicit CellList(int dimension) : dimension_(dimension) {}

    /// Neighbours within radius of every fluid and wall particle (dummy particles get empty
    /// rows: nothing is computed for them); inactive particles are nobody's neighbours.
    void build(const ParticleSet& particles, scalar radius, NeighbourList& list);

private:
    int dimension_;
    std::vector<std::size_t> cellOf_;
    std::vector<std::size_t> cellStart_;
    std::vector<int> sorted_;
    std::vector<std::size_t> count_;
};

} // namespace mps
