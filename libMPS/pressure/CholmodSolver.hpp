#pragma once
// Direct solve by sparse Cholesky factorisation (SuiteSparse CHOLMOD). The only file in
// libMPS that includes CHOLMOD.

#include "pressure/LinearSolver.hpp"

namespace mps::pressure {

/// Factorises A each solve and back-substitutes; exact to round-off.
class CholmodSolver : public LinearSolver
{
public:
    SolverPerformance solve(const SparseMatrix& A, const VectorX& b, VectorX& x) override;
};

} // namespace mps::pressure
