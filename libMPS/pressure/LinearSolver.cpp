#include "pressure/LinearSolver.hpp"

#include "pressure/CholmodSolver.hpp"
#include "pressure/PCGSolver.hpp"

#include <iostream>

namespace mps::pressure {

scalar normalisedResidual(const SparseMatrix& A, const VectorX& b, const VectorX& x)
{
    const scalar normB = b.norm();
    const scalar r = (b - A * x).norm();
    if (normB == 0) return r == 0 ? 0 : 1;
    return r / normB;
}

std::unique_ptr<LinearSolver> LinearSolver::New(const io::Dictionary& dict)
{
    const word solver = dict.getWord("solver", {"PCG", "CHOLMOD"});
    if (solver == "CHOLMOD")
    {
        std::cout << "Selecting pressure solver CHOLMOD (sparse Cholesky)" << std::endl;
        return std::make_unique<CholmodSolver>();
    }
    const word preconditioner =
        dict.getWordOrDefault("preconditioner", {"DIC", "diagonal"}, "DIC");
    const scalar tolerance = dict.getOrDefault<scalar>("tolerance", 1e-8);
    const label maxIter = dict.getOrDefault<label>("maxIter", 1000);
    std::cout << "Selecting pressure solver PCG, preconditioner " << preconditioner
              << ", tolerance " << tolerance << ", maxIter " << maxIter << std::endl;
    return std::make_unique<PCGSolver>(preconditioner == "DIC" ? PCGSolver::Preconditioner::DIC
                                                               : PCGSolver::Preconditioner::diagonal,
                                       tolerance, maxIter);
}

} // namespace mps::pressure
