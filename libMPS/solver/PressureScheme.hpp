#pragma once
// The pressure scheme: how one time step finds the pressure and moves the particles. Chosen
// in system/mpsSolution by pressureScheme { model <name>; <name>Coeffs { } } from the table
// pressureSchemes() (default semiImplicit):
//   semiImplicit        the pressure Poisson equation of the paper (Wu, Tan & Xing 2014, eq. 4):
//                       prediction, PPE, correction (SemiImplicitScheme.hpp)
//   weaklyCompressible  an equation of state for the pressure, density by the continuity
//                       equation, explicit substeps
//                       (WeaklyCompressibleJandaghianShakibaeinia2020.hpp)
// Each scheme borrows the FlowState (the particles, neighbours and shared models) and owns the
// models it alone uses; the entries of system/mpsSolution and system/mpsSchemes it does not
// read are named once in the log.

#include "io/SelectionTable.hpp"
#include "pressure/LinearSolver.hpp"
#include "solver/FlowState.hpp"

#include <filesystem>
#include <iosfwd>

namespace mps::solver {

/// Advances the particles by one time step of controlDict.
class PressureScheme
{
public:
    virtual ~PressureScheme() = default;
    virtual word name() const = 0;
    /// Move the particles from time t to t + dt (any reordering is done before).
    virtual void advance(scalar t, scalar dt) = 0;
    /// The log line(s) of the pressure after a step (the PPE's residuals, or the substeps).
    virtual void report(std::ostream& os) const = 0;
    /// What the end of the log says of the run's solves or searches (empty: nothing).
    virtual std::string summary() const = 0;
    /// The PPE's linear solver and its last solve, for a scheme that has one (else nullptr).
    virtual const pressure::LinearSolver* linearSolver() const { return nullptr; }
    virtual const pressure::SolverPerformance* lastSolve() const { return nullptr; }
};

/// The pressure schemes by name, constructed from the pressureScheme dictionary, the whole of
/// system/mpsSolution and the flow.
using PressureSchemeTable =
    io::SelectionTable<PressureScheme, const io::Dictionary&, FlowState&>;
PressureSchemeTable& pressureSchemes();

/// The scheme of system/mpsSolution's pressureScheme { } (semiImplicit if it is absent).
std::unique_ptr<PressureScheme> selectPressureScheme(const io::Dictionary& solution,
                                                     FlowState& flow);

/// Log, once, the entries of dict among keywords that are present and that a scheme does not
/// read ("    not used by pressureScheme <scheme>: pressure, collision (system/mpsSolution)").
void reportUnused(const word& scheme, const io::Dictionary& dict,
                  const std::vector<std::string>& keywords);

} // namespace mps::solver
