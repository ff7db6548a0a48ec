// solidBodyMotionFunction oscillatingLinearMotion;
// oscillatingLinearMotionCoeffs { amplitude (A B C); omega w; }: d = A sin(w t) [w in rad/s].

#include "motion/MotionFunction.hpp"

#include <cmath>

namespace mps::motion {

namespace {

class OscillatingLinearMotion : public MotionFunction
{
public:
    explicit OscillatingLinearMotion(const io::Dictionary& dict)
    {
        const io::Dictionary coeffs = io::coeffsDict(dict, "oscillatingLinearMotion");
        coeffs.checkKeywords({"amplitude", "omega"});
        amplitude_ = coeffs.get<Vector>("amplitude");
        omega_ = coeffs.get<scalar>("omega");
    }

    RigidMotion at(scalar t) const override
    {
        const scalar s = std::sin(omega_ * t), c = std::cos(omega_ * t);
        return RigidMotion::translating(amplitude_ * s, amplitude_ * omega_ * c,
                                        -amplitude_ * omega_ * omega_ * s);
    }

private:
    Vector amplitude_;
    scalar omega_;
};

const bool added = motionFunctions().add<OscillatingLinearMotion>("oscillatingLinearMotion");

} // namespace

} // namespace mps::motion
