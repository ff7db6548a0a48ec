#pragma once
// The semi-implicit MPS: the prediction-correction step of Wu, Tan & Xing 2014, §2-4.
// Selected by pressureScheme { model semiImplicit; } (the default). One step, as in the paper:
//   findNeighbours        cell list at r^n
//   pushBodies            not in the paper: floating bodies take the fluid's load at r^n, p^n
//                         (bodies/FloatingBody.hpp)
//   recordStartOfStep     the PPE source notes what it needs of r^n, v^n (the error-
//                         compensating source: n^n, Dn/Dt^n; the others nothing)
//   predict               v* = v^n + dt (g + nu lap v^n + f_wall), r* = r^n + dt v*
//                                                                          (eqs. 2, 3, 16)
//                         (lap: the Laplacian model, system/mpsSchemes `laplacian`, as in the PPE)
//   moveWalls             not in the paper: the walls of moving parts to t^{n+1}, with their
//                         velocity there (constant/motionProperties, motion/MovingWalls.hpp)
//   collide               collision model on v*, r*                                  (§4.2)
//   findNeighbours        cell list at r*
//   computeNumberDensity  n*                                                         (eq. 8)
//   detectFreeSurface     numberDensity (eq. 15) or arc (§4.1)
//   solvePressure         PPE for p^{n+1}                                            (eq. 4)
//                         then the dummy particles' pressure (wall-pressure model, none by default)
//   correct               v^{n+1} = v* - dt/rho grad p^{n+1}, r^{n+1}                (eqs. 5, 6)
//                         (grad: the gradient model, system/mpsSchemes `gradient`)
//   takeReactions         not in the paper: bodies with fluidLoad pairReactions take minus what
//                         the fluid took from their particles
//   shiftParticles        not in the paper: particle shifting (model none by default)
//
// In a parallel run the verbs share with the halo what their neighbours need (r*, v* after
// collide; n; surface flags; p after the solve and after the dummies' pressure; r before
// shifting) and the PPE has the owned rows of one distributed matrix.
//
// Its own models: system/mpsSolution's pressure { } (linear solver, source), collision and
// wallRepulsion; system/mpsSchemes' gradient and positionUpdate.

#include "boundaries/WallRepulsion.hpp"
#include "collision/CollisionModel.hpp"
#include "operators/GradientModel.hpp"
#include "pressure/PressureEquation.hpp"
#include "solver/PositionUpdate.hpp"
#include "solver/PressureScheme.hpp"

namespace mps::solver {

/// The semi-implicit MPS: each step a prediction, the PPE and a correction.
class SemiImplicitScheme : public PressureScheme
{
public:
    SemiImplicitScheme(const io::Dictionary& dict, const io::Dictionary& solution,
                       FlowState& flow);
    word name() const override { return "semiImplicit"; }
    void advance(scalar t, scalar dt) override;
    /// The PPE solver's residuals and iterations (a solve that did not converge has stopped
    /// the run: solvePressure).
    void report(std::ostream& os) const override;
    /// The linear solver's (CHOLMOD's analyses reused, BoomerAMG's hierarchies built).
    std::string summary() const override { return linearSolver_->summary(); }
    const pressure::LinearSolver* linearSolver() const override { return linearSolver_.get(); }
    const pressure::SolverPerformance* lastSolve() const override { return &lastSolve_; }

private:
    // The verbs of one step
    void pushBodies(scalar t, scalar dt);
    void recordStartOfStep();
    void predict(scalar dt);
    void collide(scalar dt);
    void shareMoved();
    void computeNumberDensity();
    void detectFreeSurface();
    void solvePressure(scalar dt);
    void correct(scalar dt);
    void takeReactions();
    void shiftParticles();

    FlowState& flow_;
    std::unique_ptr<operators::GradientModel> gradient_; ///< pressure gradient of correct
    std::unique_ptr<PositionUpdate> positionUpdate_;
    std::unique_ptr<pressure::LinearSolver> linearSolver_;
    std::unique_ptr<pressure::PressureSource> pressureSource_;
    std::unique_ptr<pressure::PressureEquation> pressureEquation_;
    std::unique_ptr<collision::CollisionModel> collision_;
    std::unique_ptr<boundaries::WallRepulsion> wallRepulsion_;

    vectorField positionOld_, velocityOld_, velocityStar_, work_;
    vectorField viscousReaction_; ///< at the walls, for bodies that take pair reactions
    pressure::SolverPerformance lastSolve_;
};

} // namespace mps::solver
