#pragma once
// A rigid motion at one instant: x = R x0 + t maps a point's position at time 0 to its
// position now, with the rates of the motion, so that every point of the part has
//     v(x) = t' + omega x (x - t),
//     a(x) = t'' + alpha x (x - t) + omega x (omega x (x - t)),
// (x - t = R x0; omega the angular velocity, R' = [omega]x R, alpha = omega'). Motion functions
// (MotionFunction.hpp) return one for a time; walls that move take their particles' positions,
// velocities and accelerations from it.

#include "core/Types.hpp"

#include <Eigen/Geometry>

namespace mps::motion {

struct RigidMotion
{
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< R
    Vector translation = Vector::Zero();                     ///< t
    Vector translationRate = Vector::Zero();                 ///< t'
    Vector translationAcceleration = Vector::Zero();         ///< t''
    Vector angularVelocity = Vector::Zero();                 ///< omega
    Vector angularAcceleration = Vector::Zero();             ///< alpha

    /// Where the point that was at x0 at time 0 is now.
    Vector position(const Vector& x0) const { return rotation * x0 + translation; }
    /// The velocity of the part's point now at x.
    Vector velocity(const Vector& x) const;
    /// The acceleration of the part's point now at x.
    Vector acceleration(const Vector& x) const;

    /// A translation d(t) with its rates.
    static RigidMotion translating(const Vector& d, const Vector& rate, const Vector& acceleration);
    /// A rotation by R about centre (x = R (x0 - c) + c), turning at omega, alpha.
    static RigidMotion rotatingAbout(const Vector& centre, const Eigen::Matrix3d& R,
                                     const Vector& omega, const Vector& alpha);
    /// This motion followed by next: x = next(this(x0)).
    RigidMotion then(const RigidMotion& next) const;
};

} // namespace mps::motion
