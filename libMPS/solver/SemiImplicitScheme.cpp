#include "solver/SemiImplicitScheme.hpp"

#include "core/Error.hpp"
#include "operators/Operators.hpp"

#include <ostream>
#include <sstream>

namespace mps::solver {

namespace {
const bool added = pressureSchemes().add<SemiImplicitScheme>("semiImplicit");
}

SemiImplicitScheme::SemiImplicitScheme(const io::Dictionary& dict,
                                       const io::Dictionary& solution, FlowState& flow)
    : flow_(flow)
{
    io::coeffsDict(dict, "semiImplicit").checkKeywords({});
    positionUpdate_ =
        positionUpdates().select(flow_.schemes, "positionUpdate", io::Default{"corrected"});
    gradient_ = operators::gradientModels().select(flow_.schemes, "gradient",
                                                   io::Default{"KoshizukaOka1996"}, flow_.kernel);

    const io::Dictionary& pressureDict = solution.subDict("pressure");
    std::vector<std::string> pressureKeywords{"solver",        "preconditioner", "tolerance",
                                              "maxIter",       "clampNegative",  "relaxation",
                                              "source"};
    for (const auto& name : pressure::linearSolvers().names())
        pressureKeywords.push_back(name + "Coeffs");
    pressure::pressureSources().checkKeywords(pressureDict, pressureKeywords);
    linearSolver_ = pressure::linearSolvers().select(pressureDict, "solver");
    pressureSource_ = pressure::pressureSources().select(
        pressureDict, "source", io::Default{"numberDensity"}, flow_.kernel, flow_.properties.rho);
    pressureEquation_ = std::make_unique<pressure::PressureEquation>(
        pressureDict, flow_.kernel, *linearSolver_, *pressureSource_, flow_.laplacian.get());
    if (flow_.parallel)
    {
        if (!linearSolver_->distributed())
            pressureDict.fatal("pressure solver " + pressureDict.get<word>("solver") +
                                   " solves on one rank only; with -parallel use solver BoomerAMG",
                               pressureDict.entry("solver").line);
        pressureEquation_->distributeOver(&flow_.parallel->exchange());
    }
    collision_ = collision::selectCollision(solution.subDictOrEmpty("collision"),
                                            flow_.properties.L0);
    wallRepulsion_ = boundaries::selectWallRepulsion(
        solution.subDictOrEmpty("wallRepulsion"), flow_.properties.g.norm(), flow_.properties.L0);
    if (flow_.movingWalls.takesPairReactions() && !gradient_->antisymmetric())
        throw FatalError("a floating body takes the pair reactions of the fluid (constant/"
                         "motionProperties, fluidLoad pairReactions), and gradient " +
                         gradient_->name() + " is not antisymmetric: use gradient "
                         "antisymmetric (system/mpsSchemes)");
    // a start time written by the weakly compressible scheme: its density is not this
    // scheme's state and is not written again
    flow_.particles.density.assign(flow_.particles.size(), 0.0);
}

void SemiImplicitScheme::advance(scalar t, scalar dt)
{
    flow_.findNeighbours();
    pushBodies(t, dt);
    recordStartOfStep();
    predict(dt);
    flow_.moveWalls(t + dt);
    collide(dt);
    shareMoved();
    flow_.findNeighbours();
    computeNumberDensity();
    detectFreeSurface();
    solvePressure(dt);
    correct(dt);
    takeReactions();
    shiftParticles();
}

// not in the paper: floating bodies take the fluid's load at r^n, p^n and move to t^{n+1}
// (bodies/FloatingBody.hpp); their walls are placed there by moveWalls. Decomposed: each
// rank's own wall particles of the bodies, their neighbours with the halo's (every pair once
// over the ranks), and the ranks' loads added.
void SemiImplicitScheme::pushBodies(scalar t, scalar dt)
{
    if (!flow_.movingWalls.hasBodies()) return;
    PhaseTimer::Scope scope(flow_.timer, "floating bodies");
    flow_.movingWalls.pushBodies(flow_.particles, flow_.neighbours, t, dt, flow_.ownedParticles(),
                                 flow_.rankSum());
}

void SemiImplicitScheme::recordStartOfStep()
{
    PhaseTimer::Scope scope(flow_.timer, "pressure assembly");
    pressureSource_->startOfStep(flow_.particles, flow_.neighbours, flow_.weights);
}

// v* = v^n + dt (g + nu <lap v>^n + f_wall);  r* = r^n + dt v*       [eqs. 2, 3, 16]
void SemiImplicitScheme::predict(scalar dt)
{
    PhaseTimer::Scope scope(flow_.timer, "prediction");
    ParticleSet& particles = flow_.particles;
    positionOld_ = particles.position;
    velocityOld_ = particles.velocity;
    flow_.laplacian->laplacian(particles, flow_.neighbours, flow_.weights, particles.velocity,
                               work_);
    if (flow_.movingWalls.takesPairReactions())
        flow_.laplacian->wallReaction(particles, flow_.neighbours, flow_.weights,
                                      particles.velocity, viscousReaction_);
    const auto& props = flow_.properties;
    const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) work_[i] = props.nu * work_[i] + props.g;
    wallRepulsion_->addTo(particles, flow_.neighbours, work_);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!particles.isFluid(i)) continue;
        particles.velocity[i] += dt * work_[i];
        particles.position[i] += dt * particles.velocity[i];
    }
}

void SemiImplicitScheme::collide(scalar dt)
{
    PhaseTimer::Scope scope(flow_.timer, "collision");
    collision_->collide(flow_.particles, flow_.neighbours, dt);
    velocityStar_ = flow_.particles.velocity;
}

// parallel: the ghosts' r*, v* from their owners; no particle may have moved further than the
// halo's margin, or the halo built at r^n may miss a neighbour at r*
void SemiImplicitScheme::shareMoved()
{
    if (!flow_.parallel) return;
    PhaseTimer::Scope scope(flow_.timer, "halo exchange");
    flow_.checkHaloMargin(positionOld_);
    flow_.shareWithHalo(flow_.particles.position);
    flow_.shareWithHalo(flow_.particles.velocity);
}

void SemiImplicitScheme::computeNumberDensity()
{
    PhaseTimer::Scope scope(flow_.timer, "number density");
    operators::numberDensity(flow_.particles, flow_.neighbours, flow_.weights.numberDensity,
                             flow_.particles.numberDensity);
    flow_.shareWithHalo(flow_.particles.numberDensity);
}

void SemiImplicitScheme::detectFreeSurface()
{
    PhaseTimer::Scope scope(flow_.timer, "free surface");
    flow_.freeSurface->detect(flow_.particles, flow_.neighbours, flow_.particles.numberDensity,
                              flow_.particles.freeSurface);
    flow_.shareWithHalo(flow_.particles.freeSurface);
}

void SemiImplicitScheme::solvePressure(scalar dt)
{
    ParticleSet& particles = flow_.particles;
    {
        PhaseTimer::Scope scope(flow_.timer, "pressure assembly");
        pressureEquation_->assemble(particles, flow_.neighbours, flow_.weights, dt);
    }
    PhaseTimer::Scope scope(flow_.timer, "pressure solve");
    lastSolve_ = pressureEquation_->solveAssembled(particles);
    // an unconverged pressure is not a solution of eq. 4: the run stops (the last written
    // time stays intact) rather than carrying it into the velocities
    if (!lastSolve_.converged)
    {
        std::ostringstream s;
        s << "the pressure solver did not converge: " << lastSolve_.solverName << " stopped after "
          << lastSolve_.iterations << " iterations at a normalised residual of "
          << lastSolve_.finalResidual << " (initial " << lastSolve_.initialResidual
          << "; system/mpsSolution, pressure: tolerance, maxIter)";
        throw FatalError(s.str());
    }
    flow_.shareWithHalo(particles.pressure);
    flow_.wallPressure->assign(particles, flow_.neighbours, flow_.weights.gradient,
                               flow_.movingWalls);
    flow_.shareWithHalo(particles.pressure);
}

// v^{n+1} = v* - dt/rho <grad p^{n+1}>                                 [eq. 5]
void SemiImplicitScheme::correct(scalar dt)
{
    PhaseTimer::Scope scope(flow_.timer, "correction");
    ParticleSet& particles = flow_.particles;
    gradient_->gradient(particles, flow_.neighbours, flow_.weights.gradient, particles.pressure,
                        work_, flow_.wallPressure->dummiesInGradient());
    const std::size_t n = particles.size();
    const scalar factor = dt / flow_.properties.rho;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (particles.isFluid(i)) particles.velocity[i] -= factor * work_[i];
    positionUpdate_->update(particles, positionOld_, velocityOld_, velocityStar_, dt);
}

// not in the paper: floating bodies with fluidLoad pairReactions take minus what the fluid
// took from their particles in this step (bodies/FloatingBody.hpp)
void SemiImplicitScheme::takeReactions()
{
    if (!flow_.movingWalls.takesPairReactions()) return;
    PhaseTimer::Scope scope(flow_.timer, "floating bodies");
    const vectorField& pressureGradient = work_; // correct()'s, with the walls' reactions
    flow_.movingWalls.takeReactions(flow_.particles, viscousReaction_, pressureGradient,
                                    flow_.ownedParticles(), flow_.rankSum());
}

// not in the paper (none unless chosen): particles moved towards a uniform distribution
void SemiImplicitScheme::shiftParticles()
{
    PhaseTimer::Scope scope(flow_.timer, "shifting");
    flow_.shareWithHalo(flow_.particles.position);
    flow_.shifting->shift(flow_.particles, flow_.neighbours, flow_.weights.gradient, flow_.kernel);
}

void SemiImplicitScheme::report(std::ostream& os) const
{
    os << lastSolve_.solverName << ":  Solving for p, Initial residual = "
       << lastSolve_.initialResidual << ", Final residual = " << lastSolve_.finalResidual
       << ", No Iterations " << lastSolve_.iterations << "\n";
}

} // namespace mps::solver
