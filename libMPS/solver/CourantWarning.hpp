#pragma once
// With a fixed time step (adjustTimeStep no) nothing holds the Courant number v_max dt / L0 at
// maxCo (eq. 12): the log says when it passes maxCo, and again at each new height, so that a
// run that outruns its time step says so before it fails.

#include "core/Types.hpp"
#include "io/Time.hpp"

#include <iosfwd>

namespace mps::solver {

/// Warns when a fixed deltaT lets the Courant number pass maxCo.
class CourantWarning
{
public:
    /// Each warning after the first waits for a Courant number this many times the last one.
    static constexpr scalar growth = 1.5;

    /// Check the step about to be taken at Courant number courant; warns on os the first time it
    /// passes maxCo and whenever it passes growth times the last one warned of.
    void check(std::ostream& os, const io::Time& time, scalar courant);

private:
    scalar warnedAt_ = 0;
};

} // namespace mps::solver
