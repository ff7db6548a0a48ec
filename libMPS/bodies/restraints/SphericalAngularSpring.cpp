// sixDoFRigidBodyMotionRestraint sphericalAngularSpring; stiffness k; damping c;
// referenceOrientation R_ref (9 components, default the orientation at t = 0):
// tau = -k theta - c omega, theta the rotation vector (axis times angle) of R R_ref^T.

#include "bodies/restraints/Restraint.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace mps::bodies {

namespace {

class SphericalAngularSpring : public Restraint
{
public:
    explicit SphericalAngularSpring(const io::Dictionary& dict)
        : stiffness_(readCoefficient(dict, "stiffness")),
          damping_(readCoefficient(dict, "damping", 0.0))
    {
        dict.checkKeywords({"sixDoFRigidBodyMotionRestraint", "stiffness", "damping",
                            "referenceOrientation"});
        reference_.setIdentity();
        if (dict.found("referenceOrientation"))
        {
            const std::vector<scalar> R = dict.get<std::vector<scalar>>("referenceOrientation");
            const int line = dict.entry("referenceOrientation").line;
            if (R.size() != 9) dict.fatal("referenceOrientation is a tensor of 9 components", line);
            for (int k = 0; k < 9; ++k) reference_(k / 3, k % 3) = R[k];
            if ((reference_.transpose() * reference_ - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
                reference_.determinant() < 0)
                dict.fatal("referenceOrientation is not a rotation", line);
        }
    }

    void restrain(const RigidBody& body, Vector&, Vector& moment) const override
    {
        const Eigen::AngleAxisd turn(body.rotation() * reference_.transpose());
        moment -= stiffness_ * turn.angle() * turn.axis() + damping_ * body.angularVelocity();
    }

    scalar rate(const RigidBody& body) const override
    {
        const scalar I = body.turningInertia();
        return std::sqrt(stiffness_ / I) + damping_ / I;
    }

private:
    scalar stiffness_, damping_;
    Eigen::Matrix3d reference_;
};

const bool added = restraints().add<SphericalAngularSpring>("sphericalAngularSpring");

} // namespace

} // namespace mps::bodies
