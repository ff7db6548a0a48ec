#include "bodies/RigidBody.hpp"

#include "core/Error.hpp"

#include <limits>
#include <sstream>

namespace mps::bodies {

MassProperties massProperties(const vectorField& points, scalar particleMass, scalar L0,
                              int dimension)
{
    MassProperties p;
    if (points.empty()) return p;
    p.mass = particleMass * static_cast<scalar>(points.size());
    for (const Vector& r : points) p.centreOfMass += r;
    p.centreOfMass /= static_cast<scalar>(points.size());
    const Eigen::Matrix3d cell =
        dimension == 3 ? Eigen::Matrix3d(Eigen::Vector3d::Constant(L0 * L0 / 6).asDiagonal())
                       : Eigen::Matrix3d(Eigen::Vector3d(L0 * L0 / 12, L0 * L0 / 12, L0 * L0 / 6)
                                             .asDiagonal());
    for (const Vector& x : points)
    {
        const Vector r = x - p.centreOfMass;
        p.inertia += particleMass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
        p.inertia += particleMass * cell;
    }
    return p;
}

Freedom Freedom::planar()
{
    Freedom f;
    f.translation = Eigen::Vector3d(1, 1, 0).asDiagonal();
    f.rotation = Rotation::axis;
    f.axis = Vector::UnitZ();
    return f;
}

RigidBody::RigidBody(const MassProperties& properties, const Freedom& freedom)
    : freedom_(freedom), mass_(properties.mass), centre0_(properties.centreOfMass),
      centre_(properties.centreOfMass)
{
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(properties.inertia);
    moments_ = principal.eigenvalues();
    if (!(mass_ > 0) || !(moments_.minCoeff() > 0))
    {
        std::ostringstream s;
        s << "a rigid body needs a positive mass and a positive definite moment of inertia: mass "
          << mass_ << ", principal moments " << moments_.transpose();
        throw FatalError(s.str());
    }
    Q0_ = principal.eigenvectors();
    if (Q0_.determinant() < 0) Q0_.col(2) = -Q0_.col(2); // a rotation, not a reflection
    Q_ = Q0_;
    freedom_.axis.normalize();
    axialMoment_ = freedom_.axis.dot(properties.inertia * freedom_.axis);
}

Vector RigidBody::allowedMoment(const Vector& moment) const
{
    switch (freedom_.rotation)
    {
    case Freedom::Rotation::none: return Vector::Zero();
    case Freedom::Rotation::axis: return freedom_.axis.dot(moment) * freedom_.axis;
    case Freedom::Rotation::free: break;
    }
    return moment;
}

scalar RigidBody::turningInertia() const
{
    switch (freedom_.rotation)
    {
    case Freedom::Rotation::none: return std::numeric_limits<scalar>::infinity();
    case Freedom::Rotation::axis: return axialMoment_;
    case Freedom::Rotation::free: break;
    }
    return moments_.minCoeff();
}

void RigidBody::kick(const Vector& force, const Vector& moment, scalar dt)
{
    setLoad(force, moment);
    velocity_ += 0.5 * dt * force_ / mass_;
    pi_ += 0.5 * dt * (Q_.transpose() * moment_);
}

void RigidBody::setLoad(const Vector& force, const Vector& moment)
{
    force_ = freedom_.translation * force;
    moment_ = allowedMoment(moment);
}

// the free rotor's flow about body axis k for dt: a turn by dt pi_k / I_k about it
void RigidBody::rotateAbout(int axis, scalar dt)
{
    const scalar angle = dt * pi_[axis] / moments_[axis];
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Vector::Unit(axis)).toRotationMatrix();
    Q_ = Q_ * R;
    pi_ = R.transpose() * pi_;
}

void RigidBody::drift(scalar dt)
{
    centre_ += dt * velocity_;
    switch (freedom_.rotation)
    {
    case Freedom::Rotation::none: return;
    case Freedom::Rotation::axis:
    {
        // a wheel on its axle: L = a L_a is kept, the body turns by dt L_a / I_a about a
        const Vector L = Q_ * pi_;
        const scalar angle = dt * freedom_.axis.dot(L) / axialMoment_;
        Q_ = Eigen::AngleAxisd(angle, freedom_.axis).toRotationMatrix() * Q_;
        pi_ = Q_.transpose() * L;
        return;
    }
    case Freedom::Rotation::free:
        rotateAbout(0, dt / 2);
        rotateAbout(1, dt / 2);
        rotateAbout(2, dt);
        rotateAbout(1, dt / 2);
        rotateAbout(0, dt / 2);
        return;
    }
}

void RigidBody::restore(const State& s)
{
    centre_ = s.centre;
    velocity_ = s.velocity;
    pi_ = s.angularMomentum;
    force_ = s.force;
    moment_ = s.moment;
    Q_ = s.orientation;
}

Vector RigidBody::angularVelocity() const
{
    switch (freedom_.rotation)
    {
    case Freedom::Rotation::none: return Vector::Zero();
    case Freedom::Rotation::axis:
        return freedom_.axis.dot(Q_ * pi_) / axialMoment_ * freedom_.axis;
    case Freedom::Rotation::free: break;
    }
    return Q_ * pi_.cwiseQuotient(moments_);
}

motion::RigidMotion RigidBody::motion() const
{
    motion::RigidMotion m;
    m.rotation = rotation();
    m.translation = centre_ - m.rotation * centre0_;
    const Vector omega = angularVelocity();
    // Euler's equations in body axes, I w' = tau - w x I w; about a fixed axis I_a w' = a.tau
    Vector alpha = Vector::Zero();
    if (freedom_.rotation == Freedom::Rotation::free)
    {
        const Vector wBody = pi_.cwiseQuotient(moments_);
        const Vector tauBody = Q_.transpose() * moment_;
        alpha = Q_ * (tauBody - wBody.cross(pi_)).cwiseQuotient(moments_);
    }
    else if (freedom_.rotation == Freedom::Rotation::axis)
        alpha = freedom_.axis.dot(moment_) / axialMoment_ * freedom_.axis;
    const Vector toOrigin = m.translation - centre_; // t - c
    m.angularVelocity = omega;
    m.angularAcceleration = alpha;
    m.translationRate = velocity_ + omega.cross(toOrigin);
    m.translationAcceleration =
        force_ / mass_ + alpha.cross(toOrigin) + omega.cross(omega.cross(toOrigin));
    return m;
}

} // namespace mps::bodies
