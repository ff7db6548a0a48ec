#pragma once
// Time-step limits of the semi-implicit method [Wu et al. 2014, eqs. 12-14]:
//   dt <= min( Co L0 / v_max ,  0.125 L0^2 / (mu/rho) )     Co = 0.1 in the paper (maxCo)

#include "core/Types.hpp"

namespace mps::solver {

/// The largest step allowed by eqs. (12)-(14); v_max = 0 leaves only the viscous limit.
scalar stableTimeStep(scalar vMax, scalar L0, scalar nu, scalar maxCo);

/// The Courant number v_max dt / L0 of a step.
inline scalar courantNumber(scalar vMax, scalar dt, scalar L0) { return vMax * dt / L0; }

} // namespace mps::solver
