#pragma once
// A rigid body that the water moves: its mass properties, its state and its time integration,
// after OpenFOAM's sixDoFRigidBodyMotion and its symplectic solver (Dullweber, Leimkuhler &
// McLachlan 1997, J. Chem. Phys. 107:5840). With the centre of mass c, its velocity v, the
// orientation Q (body axes to case axes: the principal axes of inertia, moments I_k) and the
// angular momentum in body axes pi, one step of dt under the force F and moment tau (about c):
//   kick   v += dt/2 F/m,  pi += dt/2 Q^T tau
//   drift  c += dt v;  the free rotor split into exact rotations about single body axes,
//          x (dt/2), y (dt/2), z (dt), y (dt/2), x (dt/2): about axis k by dt_k pi_k / I_k,
//          Q <- Q R_k, pi <- R_k^T pi
//   kick   with the force and moment at the new position
// For a constant force the centre follows c0 + v0 t + F/(2m) t^2 exactly; without a moment the
// angular momentum Q pi is kept to round-off.
// Constraints (bodies/Constraint.hpp; a 2-D case is one: the x-y plane, turns about z) leave the
// body the translations of a subspace, with projector P_t, and the rotations about no axis, one
// axis a or every axis. The force is projected, F -> P_t F; about one axis the body turns as a
// wheel on a fixed axle: L_a += dt/2 a.tau, the drift a turn by dt L_a / I_a about a, with
// I_a = a^T I a (kept by turns about a); with no rotation left tau is dropped.

#include "core/Types.hpp"
#include "motion/RigidMotion.hpp"

#include <Eigen/Dense>

namespace mps::bodies {

/// Mass, centre of mass and inertia about it, in the case's axes.
struct MassProperties
{
    scalar mass = 0;
    Vector centreOfMass = Vector::Zero();
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// A body made of particles on the lattice of spacing L0, each of mass particleMass standing
/// for a cell (a square of side L0 in 2-D, of unit depth; a cube in 3-D) whose own inertia is
/// counted: I = sum_p m_p (|r_p|^2 1 - r_p r_p^T) + m_p L0^2/6 1 (3-D; 2-D: L0^2/6 about z,
/// L0^2/12 about x and y), r_p from the centre of mass.
MassProperties massProperties(const vectorField& points, scalar particleMass, scalar L0,
                              int dimension);

/// What the constraints leave a body: the projector onto the translations it may make, and
/// the axes it may turn about (none, one, or all three).
struct Freedom
{
    Eigen::Matrix3d translation = Eigen::Matrix3d::Identity();
    enum class Rotation { none, axis, free } rotation = Rotation::free;
    Vector axis = Vector::UnitZ(); ///< the one axis, unit
    /// A 2-D case: the x-y plane, turns about z.
    static Freedom planar();
};

class RigidBody
{
public:
    /// At rest at t = 0 with its mass properties (inertia positive definite), free to move as
    /// freedom allows.
    RigidBody(const MassProperties& properties, const Freedom& freedom);
    /// Free in 3-D (dimension 3) or in the x-y plane (dimension 2).
    RigidBody(const MassProperties& properties, int dimension)
        : RigidBody(properties, dimension == 2 ? Freedom::planar() : Freedom{})
    {
    }

    /// v += dt/2 F/m, pi += dt/2 Q^T tau (tau about the centre of mass).
    void kick(const Vector& force, const Vector& moment, scalar dt);
    /// c += dt v and the rotation by the angular momentum over dt.
    void drift(scalar dt);
    /// The force and moment the motion's acceleration is that of (the kicks of a step may
    /// each take a part of them).
    void setLoad(const Vector& force, const Vector& moment);

    /// The motion from t = 0 (x = R x0 + t), with the rates of the body's points; the
    /// acceleration of its points is that of the force and moment last kicked with.
    motion::RigidMotion motion() const;

    scalar mass() const { return mass_; }
    const Vector& centreOfMass() const { return centre_; }
    const Vector& velocity() const { return velocity_; }
    /// omega in the case's axes.
    Vector angularVelocity() const;
    /// L = Q pi in the case's axes.
    Vector angularMomentum() const { return Q_ * pi_; }
    /// R = Q Q0^T: the rotation since t = 0.
    Eigen::Matrix3d rotation() const { return Q_ * Q0_.transpose(); }
    const Vector& principalMoments() const { return moments_; }
    const Freedom& freedom() const { return freedom_; }
    /// The least moment of inertia it turns with (I_a about one axis; infinite if it cannot).
    scalar turningInertia() const;
    /// The point at t = 0 of the body's point now at x (position's inverse).
    Vector reference(const Vector& x) const
    {
        return rotation().transpose() * (x - centre_) + centre0_;
    }
    /// Where the body's point x0 (at t = 0) is now, and its velocity there.
    Vector position(const Vector& x0) const { return rotation() * (x0 - centre0_) + centre_; }
    Vector velocityAt(const Vector& x) const
    {
        return velocity_ + angularVelocity().cross(x - centre_);
    }

    /// What a restart needs beyond the mass properties: written with each time, read back.
    struct State
    {
        Vector centre, velocity, angularMomentum, force, moment; ///< pi in body axes
        Eigen::Matrix3d orientation;                            ///< Q
    };
    State state() const { return {centre_, velocity_, pi_, force_, moment_, Q_}; }
    void restore(const State& s);

private:
    void rotateAbout(int axis, scalar dt);
    /// The part of a moment the body can turn under.
    Vector allowedMoment(const Vector& moment) const;

    Freedom freedom_;
    scalar mass_;
    Vector moments_;                 ///< I_k, principal moments
    scalar axialMoment_ = 0;         ///< I_a = a^T I a (one axis)
    Eigen::Matrix3d Q0_, Q_;         ///< principal axes at t = 0 and now
    Vector centre0_, centre_, velocity_ = Vector::Zero();
    Vector pi_ = Vector::Zero();     ///< angular momentum, body axes
    Vector force_ = Vector::Zero(), moment_ = Vector::Zero(); ///< last kicked with
};

} // namespace mps::bodies
