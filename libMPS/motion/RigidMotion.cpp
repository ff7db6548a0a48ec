#include "motion/RigidMotion.hpp"

namespace mps::motion {

Vector RigidMotion::velocity(const Vector& x) const
{
    return translationRate + angularVelocity.cross(x - translation);
}

Vector RigidMotion::acceleration(const Vector& x) const
{
    const Vector r = x - translation;
    return translationAcceleration + angularAcceleration.cross(r) +
           angularVelocity.cross(angularVelocity.cross(r));
}

RigidMotion RigidMotion::translating(const Vector& d, const Vector& rate, const Vector& acceleration)
{
    RigidMotion m;
    m.translation = d;
    m.translationRate = rate;
    m.translationAcceleration = acceleration;
    return m;
}

RigidMotion RigidMotion::rotatingAbout(const Vector& centre, const Eigen::Matrix3d& R,
                                       const Vector& omega, const Vector& alpha)
{
    // t = c - R c: the point at c stays; t' = -omega x R c, t'' = -alpha x Rc - omega x (omega x Rc)
    RigidMotion m;
    const Vector Rc = R * centre;
    m.rotation = R;
    m.translation = centre - Rc;
    m.translationRate = -omega.cross(Rc);
    m.translationAcceleration = -alpha.cross(Rc) - omega.cross(omega.cross(Rc));
    m.angularVelocity = omega;
    m.angularAcceleration = alpha;
    return m;
}

RigidMotion RigidMotion::then(const RigidMotion& next) const
{
    // x = R2 (R1 x0 + t1) + t2: R = R2 R1, t = R2 t1 + t2, and the rates of each, differentiated
    // with R2' = [omega2]x R2
    const Eigen::Matrix3d& R2 = next.rotation;
    const Vector& w2 = next.angularVelocity;
    const Vector R2t1 = R2 * translation, R2t1rate = R2 * translationRate;
    const Vector R2w1 = R2 * angularVelocity;
    RigidMotion m;
    m.rotation = R2 * rotation;
    m.translation = R2t1 + next.translation;
    m.translationRate = w2.cross(R2t1) + R2t1rate + next.translationRate;
    m.translationAcceleration = next.angularAcceleration.cross(R2t1) +
                                w2.cross(w2.cross(R2t1) + R2t1rate) + w2.cross(R2t1rate) +
                                R2 * translationAcceleration + next.translationAcceleration;
    m.angularVelocity = w2 + R2w1;
    m.angularAcceleration = next.angularAcceleration + w2.cross(R2w1) + R2 * angularAcceleration;
    return m;
}

} // namespace mps::motion
