// solidBodyMotionFunction multiMotion; multiMotionCoeffs { a { solidBodyMotionFunction ...; }
// b { ... } }: the motions of the sub-dictionaries in order, each applied to the result of the
// ones before (a ship section rolling about its centre while the tank translates).

#include "motion/MotionFunction.hpp"

#include <vector>

namespace mps::motion {

namespace {

class MultiMotion : public MotionFunction
{
public:
    explicit MultiMotion(const io::Dictionary& dict)
    {
        const io::Dictionary coeffs = io::coeffsDict(dict, "multiMotion");
        for (const auto& name : coeffs.keys()) motions_.push_back(selectMotion(coeffs.subDict(name)));
        if (motions_.empty())
            coeffs.fatal("multiMotion needs at least one motion in multiMotionCoeffs", dict.line());
    }

    RigidMotion at(scalar t) const override
    {
        RigidMotion total;
        for (const auto& motion : motions_) total = total.then(motion->at(t));
        return total;
    }

private:
    std::vector<std::unique_ptr<MotionFunction>> motions_;
};

const bool added = motionFunctions().add<MultiMotion>("multiMotion");

} // namespace

} // namespace mps::motion
