#include "solver/TimeStepControl.hpp"

#include <algorithm>
#include <limits>

namespace mps::solver {

scalar stableTimeStep(scalar vMax, scalar L0, scalar nu, scalar maxCo)
{
    scalar dt = std::numeric_limits<scalar>::max();
    if (vMax > 0) dt = maxCo * L0 / vMax;
    if (nu > 0) dt = std::min(dt, 0.125 * L0 * L0 / nu);
    return dt;
}

} // namespace mps::solver
