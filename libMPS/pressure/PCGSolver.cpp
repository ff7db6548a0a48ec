#include "pressure/PCGSolver.hpp"

#include <Eigen/IterativeLinearSolvers>

namespace mps::pressure {

PCGSolver::PCGSolver(Preconditioner preconditioner, scalar tolerance, label maxIter)
    : preconditioner_(preconditioner), tolerance_(tolerance), maxIter_(maxIter)
{
}

namespace {

template <class Solver>
SolverPerformance runCG(Solver& cg, const SparseMatrix& A, const VectorX& b, VectorX& x,
                        scalar tolerance, label maxIter, const char* name)
{
    SolverPerformance perf;
    perf.solverName = name;
    perf.initialResidual = normalisedResidual(A, b, x);
    if (perf.initialResidual <= tolerance)
    {
        perf.finalResidual = perf.initialResidual;
        return perf;
    }
    cg.setTolerance(tolerance);
    cg.setMaxIterations(static_cast<Eigen::Index>(maxIter));
    cg.compute(A);
    x = cg.solveWithGuess(b, x);
    perf.iterations = static_cast<label>(cg.iterations());
    perf.finalResidual = normalisedResidual(A, b, x);
    perf.converged = cg.info() == Eigen::Success;
    return perf;
}

} // namespace

SolverPerformance PCGSolver::solve(const SparseMatrix& A, const VectorX& b, VectorX& x)
{
    if (preconditioner_ == Preconditioner::DIC)
    {
        Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper,
                                 Eigen::IncompleteCholesky<scalar, Eigen::Lower, Eigen::AMDOrdering<int>>>
            cg;
        return runCG(cg, A, b, x, tolerance_, maxIter_, "DICPCG");
    }
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper,
                             Eigen::DiagonalPreconditioner<scalar>>
        cg;
    return runCG(cg, A, b, x, tolerance_, maxIter_, "DPCG");
}

} // namespace mps::pressure
