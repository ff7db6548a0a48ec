// sixDoFRigidBodyMotionConstraint orientation: the body does not turn.

#include "bodies/constraints/Constraint.hpp"

namespace mps::bodies {

namespace {

class OrientationConstraint : public Constraint
{
public:
    OrientationConstraint(const io::Dictionary& dict, const Vector&, int)
    {
        dict.checkKeywords({"sixDoFRigidBodyMotionConstraint"});
    }

    std::vector<Vector> fixedRotations() const override
    {
        return {Vector::UnitX(), Vector::UnitY(), Vector::UnitZ()};
    }
};

const bool added = constraints().add<OrientationConstraint>("orientation");

} // namespace

} // namespace mps::bodies
