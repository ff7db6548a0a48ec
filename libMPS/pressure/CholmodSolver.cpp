#include "pressure/CholmodSolver.hpp"

#include "core/Error.hpp"

#include <Eigen/CholmodSupport>

namespace mps::pressure {

SolverPerformance CholmodSolver::solve(const SparseMatrix& A, const VectorX& b, VectorX& x)
{
    SolverPerformance perf;
    perf.solverName = "CHOLMOD";
    perf.initialResidual = normalisedResidual(A, b, x);
    const Eigen::SparseMatrix<scalar> columnMajor = A;
    Eigen::CholmodDecomposition<Eigen::SparseMatrix<scalar>, Eigen::Lower> cholesky;
    cholesky.compute(columnMajor);
    if (cholesky.info() != Eigen::Success)
        throw FatalError("CHOLMOD could not factorise the pressure matrix (not positive definite)");
    x = cholesky.solve(b);
    perf.iterations = 1;
    perf.finalResidual = normalisedResidual(A, b, x);
    return perf;
}

} // namespace mps::pressure
