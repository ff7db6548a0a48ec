#pragma once
// The log lines of one step, as OpenFOAM's solvers print them: the Courant number and time
// step before it (CourantNo.H), the pressure solve and the particle counts after it.

#include "io/Time.hpp"
#include "solver/Solver.hpp"

#include <iosfwd>

namespace mps::solver {

/// "Courant Number max: ...", "deltaT = ...", "Time = ..." for the step about to be taken;
/// returns that Courant number.
scalar reportTimeStep(std::ostream& os, const io::Time& time, const Solver& solver);

/// The pressure scheme's line (the PPE's residuals and iterations, or the substeps), and the
/// fluid and free-surface counts.
void reportStep(std::ostream& os, const Solver& solver);

} // namespace mps::solver
