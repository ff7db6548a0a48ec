#pragma once
// A 2-D shape in the x-y plane: closed loops (a polygon, or the cut of a closed surface by the
// case's plane), inside by the even-odd rule; or open polylines (the cut of an open surface),
// whose inside is behind them, against the normal each segment carries.

#include "generation/Geometry.hpp"

namespace mps::generation {

class PolygonGeometry : public Geometry
{
public:
    struct Polyline
    {
        std::vector<Vector> points;  ///< z is ignored; a closed loop does not repeat its first
        bool closed = true;
        std::vector<Vector> normals;  ///< open polylines: one per segment, pointing to the front
    };

    explicit PolygonGeometry(std::vector<Polyline> lines);

    RegionBox bounds() const override { return bounds_; }
    bool inside(const Vector& r) const override;
    void insideRow(const Lattice& lattice, long first, long last, long j, long k,
                   std::vector<char>& flags) const override;
    scalar distanceWithin(const Vector& r, scalar radius) const override;
    scalar volume() const override;
    bool closed() const override { return closed_; }
    /// The lines, the closed loops filled (generation/SurfaceWriter.hpp).
    bool writeVTK(const std::filesystem::path& file) const override;

private:
    struct Segment
    {
        Vector a, b, normal;
    };
    /// The x of every crossing of the horizontal line y by a closed loop (half-open rule).
    std::vector<scalar> crossings(scalar y) const;
    /// The segment nearest to r, and the squared distance to it.
    std::pair<const Segment*, scalar> nearest(const Vector& r) const;

    std::vector<Polyline> lines_;
    std::vector<Segment> segments_;
    RegionBox bounds_;
    bool closed_ = true;
};

} // namespace mps::generation
