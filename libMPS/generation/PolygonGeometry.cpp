#include "generation/PolygonGeometry.hpp"

#include "generation/SurfaceWriter.hpp"

#include <algorithm>
#include <cmath>

namespace mps::generation {

namespace {
Vector inPlane(Vector r)
{
    r.z() = 0;
    return r;
}

/// The point of segment ab nearest to r.
Vector nearestOnSegment(const Vector& a, const Vector& b, const Vector& r)
{
    const Vector ab = b - a;
    const scalar length2 = ab.squaredNorm();
    const scalar t = length2 > 0 ? std::clamp((r - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return a + t * ab;
}
} // namespace

PolygonGeometry::PolygonGeometry(std::vector<Polyline> lines) : lines_(std::move(lines))
{
    bounds_.min = Vector::Constant(far);
    bounds_.max = Vector::Constant(-far);
    for (const Polyline& line : lines_)
    {
        closed_ = closed_ && line.closed;
        const std::size_t n = line.points.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            const Vector p = inPlane(line.points[i]);
            bounds_.min = bounds_.min.cwiseMin(p);
            bounds_.max = bounds_.max.cwiseMax(p);
            if (i + 1 == n && !line.closed) break;
            const Vector q = inPlane(line.points[(i + 1) % n]);
            const Vector normal = line.closed || line.normals.empty() ? Vector::Zero()
                                                                     : inPlane(line.normals[i]);
            segments_.push_back({p, q, normal});
        }
    }
    bounds_.min.z() = bounds_.max.z() = 0;
}

std::vector<scalar> PolygonGeometry::crossings(scalar y) const
{
    std::vector<scalar> xs;
    for (const Segment& s : segments_)
    {
        // a segment counts when y lies in [low, high) of its ends: a vertex is crossed once
        const bool up = s.a.y() <= y && y < s.b.y();
        const bool down = s.b.y() <= y && y < s.a.y();
        if (!up && !down) continue;
        const scalar t = (y - s.a.y()) / (s.b.y() - s.a.y());
        xs.push_back(s.a.x() + t * (s.b.x() - s.a.x()));
    }
    std::sort(xs.begin(), xs.end());
    return xs;
}

std::pair<const PolygonGeometry::Segment*, scalar> PolygonGeometry::nearest(const Vector& r) const
{
    const Segment* best = nullptr;
    scalar best2 = far;
    for (const Segment& s : segments_)
    {
        const scalar d2 = (nearestOnSegment(s.a, s.b, r) - r).squaredNorm();
        if (d2 < best2)
        {
            best2 = d2;
            best = &s;
        }
    }
    return {best, best2};
}

bool PolygonGeometry::inside(const Vector& point) const
{
    const Vector r = inPlane(point);
    if (!closed_)
    {
        // behind the nearest segment of an open polyline
        const auto [segment, d2] = nearest(r);
        return segment && (r - nearestOnSegment(segment->a, segment->b, r)).dot(segment->normal) < 0;
    }
    const std::vector<scalar> xs = crossings(r.y());
    const auto left = std::lower_bound(xs.begin(), xs.end(), r.x()) - xs.begin();
    return left % 2 == 1;
}

void PolygonGeometry::insideRow(const Lattice& lattice, long first, long last, long j, long k,
                                std::vector<char>& flags) const
{
    if (!closed_) return Geometry::insideRow(lattice, first, last, j, k, flags);
    flags.assign(static_cast<std::size_t>(std::max(0L, last - first + 1)), 0);
    const std::vector<scalar> xs = crossings(lattice.site({first, j, k}).y());
    std::size_t passed = 0;
    for (long i = first; i <= last; ++i)
    {
        const scalar x = lattice.site({i, j, k}).x();
        while (passed < xs.size() && xs[passed] < x) ++passed;
        flags[static_cast<std::size_t>(i - first)] = passed % 2 == 1;
    }
}

scalar PolygonGeometry::distanceWithin(const Vector& point, scalar radius) const
{
    const scalar d = std::sqrt(nearest(inPlane(point)).second);
    return d < radius ? d : far;
}

scalar PolygonGeometry::volume() const
{
    if (!closed_) return 0;
    // even-odd: a loop inside an odd number of other loops is a hole
    scalar area = 0;
    for (const Polyline& line : lines_)
    {
        scalar signedArea = 0;
        const std::size_t n = line.points.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            const Vector& p = line.points[i];
            const Vector& q = line.points[(i + 1) % n];
            signedArea += 0.5 * (p.x() * q.y() - q.x() * p.y());
        }
        int containing = 0;
        for (const Polyline& other : lines_)
        {
            if (&other == &line) continue;
            PolygonGeometry loop({other});
            containing += loop.inside(line.points.front());
        }
        area += (containing % 2 == 0 ? 1 : -1) * std::abs(signedArea);
    }
    return area;
}

bool PolygonGeometry::writeVTK(const std::filesystem::path& file) const
{
    writeLoops(lines_, file);
    return true;
}

} // namespace mps::generation
