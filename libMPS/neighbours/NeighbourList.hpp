#pragma once
// Neighbour pairs in compressed rows: the neighbours of particle i are
// index[offset[i] .. offset[i+1]), with their distances.

#include "core/Types.hpp"

#include <vector>

namespace mps {

/// For each particle, the particles within the search radius and how far they are.
struct NeighbourList
{
    std::vector<std::size_t> offset; ///< size n+1
    std::vector<int> index;          ///< neighbour j of each pair
    std::vector<scalar> distance;    ///< |r_j - r_i| of each pair
    scalar radius = 0;               ///< the search radius they were found with

    /// The rows' offsets from their sizes, and room for their pairs.
    void setRowSizes(const std::vector<std::size_t>& sizes)
    {
        const std::size_t n = sizes.size();
        offset.resize(n + 1);
        offset[0] = 0;
        for (std::size_t i = 0; i < n; ++i) offset[i + 1] = offset[i] + sizes[i];
        index.resize(offset[n]);
        distance.resize(offset[n]);
    }

    std::size_t begin(std::size_t i) const { return offset[i]; }
    std::size_t end(std::size_t i) const { return offset[i + 1]; }
    std::size_t pairs() const { return index.size(); }
};

} // namespace mps
