// sixDoFRigidBodyMotionRestraint angularDamper; coeff c: tau = -c omega.

#include "bodies/restraints/Restraint.hpp"

namespace mps::bodies {

namespace {

class AngularDamper : public Restraint
{
public:
    explicit AngularDamper(const io::Dictionary& dict) : coeff_(readCoefficient(dict, "coeff"))
    {
        dict.checkKeywords({"sixDoFRigidBodyMotionRestraint", "coeff"});
    }

    void restrain(const RigidBody& body, Vector&, Vector& moment) const override
    {
        moment -= coeff_ * body.angularVelocity();
    }

    scalar rate(const RigidBody& body) const override
    {
        return coeff_ / body.turningInertia();
    }

private:
    scalar coeff_;
};

const bool added = restraints().add<AngularDamper>("angularDamper");

} // namespace

} // namespace mps::bodies
