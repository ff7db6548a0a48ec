// sixDoFRigidBodyMotionConstraint plane; normal n; [centreOfRotation in the plane]: the centre
// of mass moves in the plane normal to n only.

#include "bodies/constraints/Constraint.hpp"

#include <sstream>

namespace mps::bodies {

namespace {

class PlaneConstraint : public Constraint
{
public:
    PlaneConstraint(const io::Dictionary& dict, const Vector& centre, int dimension)
    {
        dict.checkKeywords({"sixDoFRigidBodyMotionConstraint", "normal", "centreOfRotation"});
        // in 2-D a normal in the x-y plane leaves a line of it, the z axis the plane itself
        const Vector n = dict.get<Vector>("normal");
        normal_ = dimension == 2 && n.norm() > 0 && std::abs(std::abs(n.normalized().z()) - 1) < 1e-9
                      ? Vector::UnitZ()
                      : readDirection(dict, "normal", dimension, true);
        if (dict.found("centreOfRotation") &&
            std::abs((dict.get<Vector>("centreOfRotation") - centre).dot(normal_)) >
                1e-6 * (1 + centre.norm()))
        {
            std::ostringstream s;
            s << "the plane passes through the body's centre of mass (" << centre.transpose()
              << "): centreOfRotation must lie in it";
            dict.fatal(s.str(), dict.entry("centreOfRotation").line);
        }
    }

    std::vector<Vector> fixedTranslations() const override { return {normal_}; }

private:
    Vector normal_;
};

const bool added = constraints().add<PlaneConstraint>("plane");

} // namespace

} // namespace mps::bodies
