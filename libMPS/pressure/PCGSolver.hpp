#pragma once
// Preconditioned conjugate gradient (Eigen::ConjugateGradient), DIC or diagonal preconditioner.

#include "pressure/LinearSolver.hpp"

namespace mps::pressure {

/// CG with tolerance on |b - A x| / |b| and an iteration limit.
class PCGSolver : public LinearSolver
{
public:
    enum class Preconditioner
    {
        DIC,
        diagonal
    };
    PCGSolver(Preconditioner preconditioner, scalar tolerance, label maxIter);
    SolverPerformance solve(const SparseMatrix& A, const VectorX& b, VectorX& x) override;

private:
    Preconditioner preconditioner_;
    scalar tolerance_;
    label maxIter_;
};

} // namespace mps::pressure
