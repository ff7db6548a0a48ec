// solidBodyMotionFunction rotatingMotion; rotatingMotionCoeffs { origin (x y z); axis (0 0 1);
// omega w; }: a turn of w t [rad] about the axis through origin, right-handed.

#include "motion/MotionFunction.hpp"

namespace mps::motion {

namespace {

class RotatingMotion : public MotionFunction
{
public:
    explicit RotatingMotion(const io::Dictionary& dict)
    {
        const io::Dictionary coeffs = io::coeffsDict(dict, "rotatingMotion");
        coeffs.checkKeywords({"origin", "axis", "omega"});
        origin_ = coeffs.get<Vector>("origin");
        const Vector axis = coeffs.get<Vector>("axis");
        if (axis.norm() == 0) coeffs.fatal("rotatingMotion needs a non-zero axis", coeffs.entry("axis").line);
        axis_ = axis.normalized();
        omega_ = coeffs.get<scalar>("omega");
    }

    RigidMotion at(scalar t) const override
    {
        const Eigen::Matrix3d R = Eigen::AngleAxisd(omega_ * t, axis_).toRotationMatrix();
        return RigidMotion::rotatingAbout(origin_, R, omega_ * axis_, Vector::Zero());
    }

private:
    Vector origin_, axis_;
    scalar omega_;
};

const bool added = motionFunctions().add<RotatingMotion>("rotatingMotion");

} // namespace

} // namespace mps::motion
