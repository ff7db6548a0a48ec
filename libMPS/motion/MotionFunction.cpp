#include "motion/MotionFunction.hpp"

namespace mps::motion {

MotionFunctionTable& motionFunctions()
{
    static MotionFunctionTable table("solid-body motion function");
    return table;
}

std::unique_ptr<MotionFunction> selectMotion(const io::Dictionary& dict)
{
    return motionFunctions().select(dict, "solidBodyMotionFunction");
}

} // namespace mps::motion
