#include "generation/Lattice.hpp"

#include <cmath>
#include <sstream>

namespace mps::generation {

bool SiteRange::empty(int dimension) const
{
    for (int d = 0; d < dimension; ++d)
        if (last[d] < first[d]) return true;
    return false;
}

Vector Lattice::site(const SiteIndex& m) const
{
    return Vector(origin.x() + (m[0] + 0.5) * L0, origin.y() + (m[1] + 0.5) * L0,
                  dimension == 3 ? origin.z() + (m[2] + 0.5) * L0 : 0.0);
}

long Lattice::nearestLine(scalar x, int d) const
{
    return std::lround((x - origin[d]) / L0);
}

SiteRange Lattice::sitesWithin(const Vector& min, const Vector& max) const
{
    SiteRange range;
    range.first = {0, 0, 0};
    range.last = {0, 0, 0};
    for (int d = 0; d < dimension; ++d)
    {
        // site m lies at origin + (m + 1/2) L0
        range.first[d] = static_cast<long>(std::ceil((min[d] - origin[d]) / L0 - 0.5));
        range.last[d] = static_cast<long>(std::floor((max[d] - origin[d]) / L0 - 0.5));
    }
    return range;
}

std::string formatPoint(const Vector& p, int dimension)
{
    std::ostringstream s;
    s << "(" << p.x() << " " << p.y();
    if (dimension == 3) s << " " << p.z();
    s << ")";
    return s.str();
}

} // namespace mps::generation
