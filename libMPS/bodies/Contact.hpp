#pragma once
// Contact of a floating body with the walls and with other bodies: a penalty (spring-dashpot)
// model with Coulomb friction, on the outer particles of each object, seen as their cells.
//
// The surface of an object is its particles whose neighbourhood (within 2.1 L0, the object's
// own particles) is one-sided: |sum_k (x_j - x_k)(2.1 L0/r_jk - 1)| above 0.2 L0 of the
// weights' sum (a flat face gives 0.49 L0, the inside 0). A particle at x of another object
// touches it where its cell (a square or cube of side L0 about x) overlaps the surface
// particles' cells, both taken along the lattice's axes in the object's frame at t = 0 (where
// createParticles drew it): with d = x - x_j, each surface cell j overlaps by the volume
// prod_k (L0 - |d_k|) (all positive), pushing along the axis of its least overlap. The
// penetration delta is the overlapping volume over a cell's face, the normal n the sum of the
// pushes: cells a spacing apart touch, a flat face is felt as a plane (the overlaps of the
// cells under a sliding particle add up to one face's), an edge or a corner as the cells' own.
// Each touching particle takes the force F = F_n n + F_t (ContactLaw),
//     F_n = max(0, k delta - c v_n),  c = 2 zeta sqrt(k m*/N),
//     zeta such that the impact of this spring-dashpot (one that pushes only, released at
//     zero force) ends at e of its closing speed, the restitution e (ContactLaw::make),
//     F_t = -min(mu F_n, m*/(8 N h) |v_t|) v_t/|v_t|   (Coulomb, regularised below
//            8 h mu F_n N/m*: the tangential velocity at most halved in a substep),
// v = v_n n + v_t the velocity of the particle relative to the other object's point there, m*
// the body's mass (the reduced mass of two bodies), N the particles touching between the two
// objects, h the substep (bodies/Bodies.hpp). The substep resolves the contact: h <= 0.2 /
// sqrt(k N/m*). A curved surface is felt as the staircase of cells the lattice draws of it.

#include "core/Types.hpp"
#include "io/Dictionary.hpp"

#include <array>
#include <optional>
#include <unordered_map>
#include <vector>

namespace mps::bodies {

/// A body's contact coefficients: contact { stiffness; restitution; friction; } in its
/// sixDoFRigidBodyMotionCoeffs. stiffness k [N/m per touching particle; 2-D: per metre of
/// depth] defaults to the body's weight on one particle at an overlap of 0.01 L0,
/// m |g| / (0.01 L0); restitution e in (0, 1] to 0.5; friction mu >= 0 to 0.3.
struct ContactLaw
{
    scalar stiffness = 0, restitution = 0.5, friction = 0.3;
    scalar dampingRatio = 0; ///< zeta of the restitution

    /// With zeta of e (a bisection over 1-D impacts: compute once, keep).
    static ContactLaw make(scalar stiffness, scalar restitution, scalar friction);
    static ContactLaw read(const io::Dictionary& coeffs, scalar mass, scalar gravity, scalar L0);
    /// Between two bodies: the mean of each coefficient.
    static ContactLaw between(const ContactLaw& a, const ContactLaw& b);
};

/// The surface particles of a rigid object at t = 0 and their normals, where other objects'
/// particles touch it.
class ContactSurface
{
public:
    ContactSurface() = default;
    /// From the object's wall and dummy particles at t = 0.
    ContactSurface(const vectorField& particles, scalar L0, int dimension);

    bool empty() const { return points_.empty(); }
    const vectorField& points() const { return points_; }

    /// Some surface particle lies within radius of x.
    bool near(const Vector& x, scalar radius) const;
    /// The penetration delta and normal n of a particle at x (both in the surface's frame at
    /// t = 0): nothing when its cell overlaps no surface cell.
    struct Touch
    {
        scalar penetration;
        Vector normal;
    };
    std::optional<Touch> touch(const Vector& x) const;

private:
    std::array<long, 3> cellOf(const Vector& x) const;
    static long long key(const std::array<long, 3>& c);
    template <class F> void forEachWithin(const Vector& x, scalar radius, F&& f) const;

    scalar L0_ = 0, cell_ = 0;
    int dimension_ = 3;
    vectorField points_;
    std::unordered_map<long long, std::vector<int>> cells_;
};

} // namespace mps::bodies
