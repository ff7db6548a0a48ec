#include "solver/CourantWarning.hpp"

#include <ostream>

namespace mps::solver {

void CourantWarning::check(std::ostream& os, const io::Time& time, scalar courant)
{
    const scalar threshold = warnedAt_ > 0 ? growth * warnedAt_ : time.maxCo();
    if (time.adjustTimeStep() || courant <= threshold) return;
    warnedAt_ = courant;
    os << "\n--> WARNING: Courant number " << courant << " at time " << time.timeName()
       << " is above maxCo " << time.maxCo() << " (eq. 12) with the fixed deltaT "
       << time.deltaT() << " s; a particle that moves further than the kernel's radius in a"
       << " step stops the run\n    (adjustTimeStep yes; in system/controlDict holds the"
       << " Courant number at maxCo)\n"
       << std::endl;
}

} // namespace mps::solver
