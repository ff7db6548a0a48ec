// solidBodyMotionFunction linearMotion; linearMotionCoeffs { velocity (U V W); }: d = U t.

#include "motion/MotionFunction.hpp"

namespace mps::motion {

namespace {

class LinearMotion : public MotionFunction
{
public:
    explicit LinearMotion(const io::Dictionary& dict)
    {
        const io::Dictionary coeffs = io::coeffsDict(dict, "linearMotion");
        coeffs.checkKeywords({"velocity"});
        velocity_ = coeffs.get<Vector>("velocity");
    }

    RigidMotion at(scalar t) const override
    {
        return RigidMotion::translating(velocity_ * t, velocity_, Vector::Zero());
    }

private:
    Vector velocity_;
};

const bool added = motionFunctions().add<LinearMotion>("linearMotion");

} // namespace

} // namespace mps::motion
