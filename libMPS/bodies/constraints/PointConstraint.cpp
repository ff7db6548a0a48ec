// sixDoFRigidBodyMotionConstraint point; [centreOfRotation at the centre of mass]: the centre of
// mass stays where it is (the body may still turn about it).

#include "bodies/constraints/Constraint.hpp"

#include <sstream>

namespace mps::bodies {

namespace {

class PointConstraint : public Constraint
{
public:
    PointConstraint(const io::Dictionary& dict, const Vector& centre, int)
    {
        dict.checkKeywords({"sixDoFRigidBodyMotionConstraint", "centreOfRotation"});
        if (dict.found("centreOfRotation") &&
            (dict.get<Vector>("centreOfRotation") - centre).norm() > 1e-6 * (1 + centre.norm()))
        {
            std::ostringstream s;
            s << "the point held is the body's centre of mass (" << centre.transpose()
              << "): a centreOfRotation elsewhere is not supported";
            dict.fatal(s.str(), dict.entry("centreOfRotation").line);
        }
    }

    std::vector<Vector> fixedTranslations() const override
    {
        return {Vector::UnitX(), Vector::UnitY(), Vector::UnitZ()};
    }
};

const bool added = constraints().add<PointConstraint>("point");

} // namespace

} // namespace mps::bodies
