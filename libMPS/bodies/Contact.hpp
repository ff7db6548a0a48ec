#pragma once
// Contact of a floating body with the walls and with other bodies: a penalty (spring-dashpot)
// model with Coulomb friction, on the outer particles of each object.
//
// The surface of an object is its particles whose neighbourhood (within 2.1 L0, the object's
// own particles) is one-sided; each carries the outward normal n_j = s_j/|s_j|,
// s_j = sum_k (x_j - x_k) (2.1 L0/r_jk - 1). A particle at x of another object touches the
// surface where the surface particles j below it (tangential offset t_j < L0, normal height
// h_j = (x - x_j).n_j) give, weighted by w_j = 1 - t_j/L0,
//     delta = sum_j w_j (L0 - h_j) / sum_j w_j > 0,   n = sum_j w_j n_j / |sum_j w_j n_j|:
// particle layers a spacing L0 apart touch, and a flat lattice wall is felt as a plane (no
// bumps from its particles as a body slides on it).
// Each touching particle takes the force F = F_n n + F_t (ContactLaw),
//     F_n = max(0, k delta - c v_n),  c = 2 zeta sqrt(k m*/N),
//     zeta such that the impact of this spring-dashpot (one that pushes only, released at
//     zero force) ends at e of its closing speed, the restitution e (ContactLaw::dampingRatio),
//     F_t = -min(mu F_n, m*/(8 N h) |v_t|) v_t/|v_t|   (Coulomb, regularised below
//            8 h mu F_n N/m*: the tangential velocity at most halved in a substep),
// v = v_n n + v_t the velocity of the particle relative to the other object's point there, m*
// the body's mass (the reduced mass of two bodies), N the particles touching between the two
// objects, h the substep (bodies/Bodies.hpp). The substep resolves the contact: h <= 0.2 /
// sqrt(k N/m*).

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
    const vectorField& normals() const { return normals_; }

    /// Some surface particle lies within radius of x.
    bool near(const Vector& x, scalar radius) const;
    /// The penetration delta and normal n of a particle at x (both in the surface's frame at
    /// t = 0); nothing when it does not touch.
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
    vectorField points_, normals_;
    std::unordered_map<long long, std::vector<int>> cells_;
};

} // namespace mps::bodies
