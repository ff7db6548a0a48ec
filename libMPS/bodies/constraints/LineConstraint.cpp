// sixDoFRigidBodyMotionConstraint line; direction d; [centreOfRotation on the line]: the centre
// of mass moves along d only.

#include "bodies/constraints/Constraint.hpp"

#include <sstream>

namespace mps::bodies {

namespace {

class LineConstraint : public Constraint
{
public:
    LineConstraint(const io::Dictionary& dict, const Vector& centre, int dimension)
        : direction_(readDirection(dict, "direction", dimension, true))
    {
        dict.checkKeywords({"sixDoFRigidBodyMotionConstraint", "direction", "centreOfRotation"});
        if (dict.found("centreOfRotation"))
        {
            const Vector off = dict.get<Vector>("centreOfRotation") - centre;
            if ((off - off.dot(direction_) * direction_).norm() > 1e-6 * (1 + centre.norm()))
            {
                std::ostringstream s;
                s << "the line passes through the body's centre of mass (" << centre.transpose()
                  << "): centreOfRotation must lie on it";
                dict.fatal(s.str(), dict.entry("centreOfRotation").line);
            }
        }
    }

    std::vector<Vector> fixedTranslations() const override { return normalsTo(direction_); }

private:
    Vector direction_;
};

const bool added = constraints().add<LineConstraint>("line");

} // namespace

} // namespace mps::bodies
