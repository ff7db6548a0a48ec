#include "solver/CourantWarning.hpp"

#include <algorithm>
#include <ostream>

namespace mps::solver {

void CourantWarning::check(std::ostream& os, const io::Time& time, scalar courant)
{
    if (time.adjustTimeStep() || courant <= time.maxCo()) return;
    if (courant <= growth * std::max(warnedAt_, time.maxCo() / growth)) return;
    warnedAt_ = courant;
    os << "\n--> WARNING: Courant number " << courant << " at time " << time.timeName()
       << " is above maxCo " << time.maxCo() << " (eq. 12) with the fixed deltaT "
       << time.deltaT() << " s; a particle that moves further than the kernel's radius in a"
       << " step stops the run\n    (adjustTimeStep yes; in system/controlDict holds the"
       << " Courant number at maxCo)\n"
       << std::endl;
}

} // namespace mps::solver
