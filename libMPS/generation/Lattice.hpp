#pragma once
// The case's lattice: every region puts its particles on the sites origin + (m + 1/2) L0,
// m integer (z = 0 in 2-D), so that water meets walls L0 apart without gaps or overlaps
// wherever two regions touch. The origin is createParticlesDict's latticeOrigin, (0 0 0)
// unless given; a lattice line is origin + m L0, halfway between two rows of sites.

#include "core/Types.hpp"

#include <array>
#include <string>

namespace mps::generation {

/// Integer site coordinates (the third is 0 in 2-D).
using SiteIndex = std::array<long, 3>;

/// The sites first .. last (inclusive) in every direction; empty when last < first.
struct SiteRange
{
    SiteIndex first{0, 0, 0}, last{-1, -1, -1};
    bool empty(int dimension) const;
};

struct Lattice
{
    Vector origin = Vector::Zero();
    scalar L0 = 1;
    int dimension = 2;

    /// The position of site m.
    Vector site(const SiteIndex& m) const;
    /// The nearest lattice line to x along direction d: x = origin[d] + line L0.
    long nearestLine(scalar x, int d) const;
    /// The sites whose positions lie within [min, max].
    SiteRange sitesWithin(const Vector& min, const Vector& max) const;
};

/// "(x y)" in 2-D, "(x y z)" in 3-D, as the log and error messages print points.
std::string formatPoint(const Vector& p, int dimension);

} // namespace mps::generation
