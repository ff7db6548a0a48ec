#include "generation/Geometry.hpp"

namespace mps::generation {

void Geometry::insideRow(const Lattice& lattice, long first, long last, long j, long k,
                         std::vector<char>& flags) const
{
    flags.assign(static_cast<std::size_t>(std::max(0L, last - first + 1)), 0);
    for (long i = first; i <= last; ++i)
        flags[static_cast<std::size_t>(i - first)] = inside(lattice.site({i, j, k}));
}

} // namespace mps::generation
