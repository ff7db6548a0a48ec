// solidBodyMotionFunction oscillatingRotatingMotion; oscillatingRotatingMotionCoeffs
// { origin (x y z); amplitude (ax ay az); omega w; }: a turn of |amplitude| sin(w t) degrees
// about the direction of amplitude through origin (a roll: amplitude (0 0 4) in 2-D). With one
// non-zero component this is OpenFOAM's motion; OpenFOAM composes several components as Euler
// angles, this turns about their common direction.

#include "motion/MotionFunction.hpp"

#include <cmath>
#include <numbers>

namespace mps::motion {

namespace {

class OscillatingRotatingMotion : public MotionFunction
{
public:
    explicit OscillatingRotatingMotion(const io::Dictionary& dict)
    {
        const io::Dictionary coeffs = io::coeffsDict(dict, "oscillatingRotatingMotion");
        coeffs.checkKeywords({"origin", "amplitude", "omega"});
        origin_ = coeffs.get<Vector>("origin");
        const Vector amplitude = coeffs.get<Vector>("amplitude") * std::numbers::pi / 180;
        amplitude_ = amplitude.norm();
        axis_ = amplitude_ > 0 ? Vector(amplitude / amplitude_) : Vector::UnitZ();
        omega_ = coeffs.get<scalar>("omega");
    }

    RigidMotion at(scalar t) const override
    {
        // angle theta = A sin(w t): theta' = A w cos(w t), theta'' = -A w^2 sin(w t)
        const scalar s = std::sin(omega_ * t), c = std::cos(omega_ * t);
        const Eigen::Matrix3d R = Eigen::AngleAxisd(amplitude_ * s, axis_).toRotationMatrix();
        return RigidMotion::rotatingAbout(origin_, R, amplitude_ * omega_ * c * axis_,
                                          -amplitude_ * omega_ * omega_ * s * axis_);
    }

private:
    Vector origin_, axis_;
    scalar amplitude_, omega_;
};

const bool added = motionFunctions().add<OscillatingRotatingMotion>("oscillatingRotatingMotion");

} // namespace

} // namespace mps::motion
