// sixDoFRigidBodyMotionConstraint axis; axis a: the body turns about a, through its centre of
// mass, only (in 2-D a is the z axis).

#include "bodies/constraints/Constraint.hpp"

namespace mps::bodies {

namespace {

class AxisConstraint : public Constraint
{
public:
    AxisConstraint(const io::Dictionary& dict, const Vector&, int dimension)
        : axis_(readDirection(dict, "axis", dimension, false))
    {
        dict.checkKeywords({"sixDoFRigidBodyMotionConstraint", "axis"});
    }

    std::vector<Vector> fixedRotations() const override { return normalsTo(axis_); }

private:
    Vector axis_;
};

const bool added = constraints().add<AxisConstraint>("axis");

} // namespace

} // namespace mps::bodies
