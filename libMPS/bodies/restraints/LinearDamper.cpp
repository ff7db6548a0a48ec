// sixDoFRigidBodyMotionRestraint linearDamper; coeff c: F = -c v at the centre of mass.

#include "bodies/restraints/Restraint.hpp"

namespace mps::bodies {

namespace {

class LinearDamper : public Restraint
{
public:
    explicit LinearDamper(const io::Dictionary& dict) : coeff_(readCoefficient(dict, "coeff"))
    {
        dict.checkKeywords({"sixDoFRigidBodyMotionRestraint", "coeff"});
    }

    void restrain(const RigidBody& body, Vector& force, Vector&) const override
    {
        force -= coeff_ * body.velocity();
    }

    scalar rate(const RigidBody& body) const override { return coeff_ / body.mass(); }

private:
    scalar coeff_;
};

const bool added = restraints().add<LinearDamper>("linearDamper");

} // namespace

} // namespace mps::bodies
