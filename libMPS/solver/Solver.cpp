#include "solver/Solver.hpp"

#include "core/Error.hpp"
#include "operators/Operators.hpp"
#include "solver/TimeStepControl.hpp"

#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace mps::solver {

PhysicalProperties readPhysicalProperties(const io::Case& caseDir)
{
    PhysicalProperties p;
    const io::Dictionary transport = caseDir.readDict("constant/transportProperties");
    transport.checkKeywords({"rho", "nu", "transportModel"});
    p.rho = transport.get<scalar>("rho");
    p.nu = transport.get<scalar>("nu");
    if (p.rho <= 0) transport.fatal("rho must be positive", transport.entry("rho").line);
    if (p.nu < 0) transport.fatal("nu must not be negative", transport.entry("nu").line);

    const io::Dictionary g = caseDir.readDict("constant/g");
    g.checkKeywords({"dimensions", "value"});
    p.g = g.get<Vector>("value");

    const io::Dictionary particles = caseDir.readDict("constant/particleProperties");
    particles.checkKeywords({"L0", "dimension", "domain"});
    p.L0 = particles.get<scalar>("L0");
    if (p.L0 <= 0)
        particles.fatal("particle spacing L0 must be positive, found " + std::to_string(p.L0),
                        particles.entry("L0").line);
    p.dimension = particles.getOrDefault<int>("dimension", 2);
    if (p.dimension != 2 && p.dimension != 3)
        particles.fatal("dimension must be 2 or 3", particles.entry("dimension").line);
    if (const io::Dictionary* domain = particles.findDict("domain"))
    {
        domain->checkKeywords({"min", "max"});
        p.domainGiven = true;
        p.domainMin = domain->get<Vector>("min");
        p.domainMax = domain->get<Vector>("max");
    }
    return p;
}

kernel::Kernel readKernel(const io::Dictionary& schemes, scalar L0, int dimension)
{
    const word name =
        schemes.getWordOrDefault("kernel", kernel::WeightFunction::names(), "koshizukaOka");
    const io::Dictionary radii = schemes.subDictOrEmpty("effectiveRadius");
    radii.checkKeywords({"numberDensity", "gradient", "laplacian"});
    auto radius = [&](const char* key) {
        const scalar r = radii.getOrDefault<scalar>(key, 2.1);
        if (r <= 1)
            radii.fatal(std::string("effective radius ") + key +
                            " must exceed 1 (it is in units of L0)",
                        radii.entry(key).line);
        return r * L0;
    };
    kernel::Kernel k(kernel::WeightFunction::New(name), radius("numberDensity"),
                     radius("gradient"), radius("laplacian"), L0, dimension);
    std::cout << "Selecting kernel " << name << "\n    effective radii (L0): numberDensity "
              << k.reNumberDensity() / L0 << ", gradient " << k.reGradient() / L0
              << ", laplacian " << k.reLaplacian() / L0 << "\n    n0 = " << k.n0()
              << ", lambda = " << k.lambda() << " m2 (lambda/L0^2 = " << k.lambda() / (L0 * L0)
              << ")" << std::endl;
    return k;
}

namespace {

/// r^{n+1} = r* + dt (v^{n+1} - v*): the position follows the corrected velocity.
void correctedPositions(ParticleSet& particles, const vectorField&, const vectorField&,
                        const vectorField& vStar, scalar dt)
{
    const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (particles.isFluid(i))
            particles.position[i] += dt * (particles.velocity[i] - vStar[i]);
}

/// r^{n+1} = r^n + dt/2 (v^n + v^{n+1}): eq. (6) as printed.
void trapezoidalPositions(ParticleSet& particles, const vectorField& rOld,
                          const vectorField& vOld, const vectorField&, scalar dt)
{
    const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (particles.isFluid(i))
            particles.position[i] = rOld[i] + 0.5 * dt * (vOld[i] + particles.velocity[i]);
}

io::Dictionary readSchemes(const io::Case& caseDir)
{
    io::Dictionary d = caseDir.readDict("system/mpsSchemes");
    d.checkKeywords({"kernel", "effectiveRadius", "positionUpdate"});
    return d;
}

} // namespace

Solver::Solver(const io::Case& caseDir, ParticleSet particles)
    : properties_(readPhysicalProperties(caseDir)), particles_(std::move(particles)),
      schemes_(readSchemes(caseDir)),
      kernel_(readKernel(schemes_, properties_.L0, properties_.dimension)),
      cellList_(properties_.dimension)
{
    const word update =
        schemes_.getWordOrDefault("positionUpdate", {"corrected", "trapezoidal"}, "corrected");
    positionUpdate_ = update == "corrected" ? &correctedPositions : &trapezoidalPositions;
    std::cout << "Selecting position update " << update << std::endl;

    const io::Dictionary solution = caseDir.readDict("system/mpsSolution");
    solution.checkKeywords(
        {"pressure", "freeSurface", "collision", "wallRepulsion", "shifting",
         "reorderInterval"});
    reorderInterval_ = solution.getOrDefault<label>("reorderInterval", 10);
    if (reorderInterval_ < 0)
        solution.fatal("reorderInterval must be 0 (never) or a number of steps",
                       solution.entry("reorderInterval").line);
    const io::Dictionary& pressureDict = solution.subDict("pressure");
    pressureDict.checkKeywords({"solver", "preconditioner", "tolerance", "maxIter", "clampNegative",
                               "relaxation", "source"});
    linearSolver_ = pressure::LinearSolver::New(pressureDict);
    const bool clamp = pressureDict.getOrDefault<bool>("clampNegative", true);
    const scalar relaxation = pressureDict.getOrDefault<scalar>("relaxation", 0.2);
    if (relaxation <= 0 || relaxation > 1)
        pressureDict.fatal("pressure relaxation must be in (0, 1]",
                           pressureDict.entry("relaxation").line);
    const word source =
        pressureDict.getWordOrDefault("source", {"numberDensity", "mixed"}, "numberDensity");
    std::cout << "    source " << source << ", relaxation " << relaxation << ", negative pressure "
              << (clamp ? "clamped to 0" : "kept") << std::endl;
    pressureEquation_ = std::make_unique<pressure::PressureEquation>(
        kernel_, properties_.rho, relaxation, clamp, *linearSolver_,
        source == "mixed" ? pressure::SourceTerm::mixed : pressure::SourceTerm::numberDensity);
    freeSurface_ = freeSurface::FreeSurfaceDetector::New(solution.subDict("freeSurface"), kernel_);
    collision_ =
        collision::CollisionModel::New(solution.subDictOrEmpty("collision"), properties_.L0);
    wallRepulsion_ = std::make_unique<boundaries::WallRepulsion>(
        solution.subDictOrEmpty("wallRepulsion"), properties_.g.norm(), properties_.L0);
    shifting_ = std::make_unique<shifting::ParticleShifting>(
        solution.subDictOrEmpty("shifting"), properties_.L0);

    // the domain: given, or the box around the initial particles, widened by two radii
    if (properties_.domainGiven)
    {
        domainMin_ = properties_.domainMin;
        domainMax_ = properties_.domainMax;
    }
    else
    {
        domainMin_ = Vector::Constant(std::numeric_limits<scalar>::max());
        domainMax_ = Vector::Constant(std::numeric_limits<scalar>::lowest());
        for (std::size_t i = 0; i < particles_.size(); ++i)
        {
            domainMin_ = domainMin_.cwiseMin(particles_.position[i]);
            domainMax_ = domainMax_.cwiseMax(particles_.position[i]);
        }
        const Vector margin = Vector::Constant(2 * kernel_.maxRadius());
        domainMin_ -= margin;
        domainMax_ += margin;
    }
    if (properties_.dimension == 2)
    {
        domainMin_.z() = std::numeric_limits<scalar>::lowest();
        domainMax_.z() = std::numeric_limits<scalar>::max();
    }
    std::cout << "Domain: particles outside (" << domainMin_.x() << " " << domainMin_.y()
              << ") .. (" << domainMax_.x() << " " << domainMax_.y()
              << ") are deactivated" << std::endl;
    escaped_ = particles_.count(ParticleType::inactive);
}

void Solver::step(scalar dt, label timeIndex)
{
    reorder(timeIndex);
    findNeighbours();
    predict(dt);
    collide(dt);
    findNeighbours();
    computeNumberDensity();
    detectFreeSurface();
    solvePressure(dt);
    correct(dt);
    shiftParticles();
    removeEscaped();
    checkSolution(dt);
}

// Sorting by cell changes no physics, only where each particle sits in memory.
void Solver::reorder(label timeIndex)
{
    if (reorderInterval_ == 0 || timeIndex % reorderInterval_ != 0) return;
    PhaseTimer::Scope scope(timer_, "reordering");
    cellList_.cellOrder(particles_, kernel_.maxRadius(), order_);
    particles_.permute(order_, reorderScratch_);
}

void Solver::findNeighbours()
{
    PhaseTimer::Scope scope(timer_, "neighbour search");
    cellList_.build(particles_, kernel_.maxRadius(), neighbours_);
    kernel_.weigh(neighbours_, weights_);
}

// v* = v^n + dt (g + nu <lap v>^n + f_wall);  r* = r^n + dt v*       [eqs. 2, 3, 16]
void Solver::predict(scalar dt)
{
    PhaseTimer::Scope scope(timer_, "prediction");
    positionOld_ = particles_.position;
    velocityOld_ = particles_.velocity;
    operators::laplacian(particles_, neighbours_, weights_.laplacian, particles_.velocity,
                         kernel_.n0Laplacian(), kernel_.lambda(), properties_.dimension, work_);
    const std::size_t n = particles_.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) work_[i] = properties_.nu * work_[i] + properties_.g;
    wallRepulsion_->addTo(particles_, neighbours_, work_);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!particles_.isFluid(i)) continue;
        particles_.velocity[i] += dt * work_[i];
        particles_.position[i] += dt * particles_.velocity[i];
    }
}

void Solver::collide(scalar dt)
{
    PhaseTimer::Scope scope(timer_, "collision");
    collision_->collide(particles_, neighbours_, dt);
    velocityStar_ = particles_.velocity;
}

void Solver::computeNumberDensity()
{
    PhaseTimer::Scope scope(timer_, "number density");
    operators::numberDensity(particles_, neighbours_, weights_.numberDensity,
                             particles_.numberDensity);
}

void Solver::detectFreeSurface()
{
    PhaseTimer::Scope scope(timer_, "free surface");
    freeSurface_->detect(particles_, neighbours_, particles_.numberDensity, particles_.freeSurface);
}

void Solver::solvePressure(scalar dt)
{
    {
        PhaseTimer::Scope scope(timer_, "pressure assembly");
        pressureEquation_->assemble(particles_, neighbours_, weights_, dt);
    }
    PhaseTimer::Scope scope(timer_, "pressure solve");
    lastSolve_ = pressureEquation_->solveAssembled(particles_);
}

// v^{n+1} = v* - dt/rho <grad p^{n+1}>                                 [eq. 5]
void Solver::correct(scalar dt)
{
    PhaseTimer::Scope scope(timer_, "correction");
    operators::gradient(particles_, neighbours_, weights_.gradient, particles_.pressure,
                        kernel_.n0Gradient(), properties_.dimension, work_);
    const std::size_t n = particles_.size();
    const scalar factor = dt / properties_.rho;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (particles_.isFluid(i)) particles_.velocity[i] -= factor * work_[i];
    positionUpdate_(particles_, positionOld_, velocityOld_, velocityStar_, dt);
}

// optional, not in the paper: inner particles moved towards sparse neighbourhoods
void Solver::shiftParticles()
{
    if (!shifting_->enabled()) return;
    PhaseTimer::Scope scope(timer_, "shifting");
    shifting_->shift(particles_, neighbours_, weights_.gradient, kernel_);
}

void Solver::removeEscaped()
{
    const std::size_t n = particles_.size();
    label now = 0;
#pragma omp parallel for schedule(static) reduction(+ : now)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!particles_.isFluid(i)) continue;
        const Vector& r = particles_.position[i];
        if ((r.array() >= domainMin_.array()).all() && (r.array() <= domainMax_.array()).all())
            continue;
        particles_.type[i] = ParticleType::inactive;
        particles_.velocity[i].setZero();
        particles_.pressure[i] = 0;
        particles_.freeSurface[i] = 0;
        ++now;
    }
    if (now > 0)
    {
        escaped_ += now;
        std::cout << "Deactivated " << now << " particle(s) leaving the domain (" << escaped_
                  << " in all)" << std::endl;
        if (particles_.count(ParticleType::fluid) == 0)
            throw FatalError("no fluid particle is left: all " + std::to_string(escaped_) +
                             " have left the domain (constant/particleProperties, domain)");
    }
}

void Solver::checkSolution(scalar dt) const
{
    // a particle that jumps further than the kernel radius in one step has run away; the
    // first such particle (lowest index) is reported, whatever the number of threads
    const scalar limit = kernel_.maxRadius() / dt;
    const std::size_t n = particles_.size();
    std::size_t first = n;
#pragma omp parallel for schedule(static) reduction(min : first)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!particles_.isFluid(i)) continue;
        const Vector& r = particles_.position[i];
        const Vector& v = particles_.velocity[i];
        const bool finite = r.allFinite() && v.allFinite() && std::isfinite(particles_.pressure[i]);
        if (!finite || v.norm() > limit) first = std::min(first, i);
    }
    if (first == n) return;
    const Vector& r = particles_.position[first];
    const Vector& v = particles_.velocity[first];
    const bool finite = r.allFinite() && v.allFinite() && std::isfinite(particles_.pressure[first]);
    std::ostringstream s;
    s << "the solution has diverged: particle id " << particles_.id[first] << " at (" << r.x()
      << " " << r.y() << " " << r.z() << ") has velocity (" << v.x() << " " << v.y() << " "
      << v.z() << ")" << (finite ? " faster than re/dt = " + std::to_string(limit) + " m/s"
                                 : " (not finite)");
    throw FatalError(s.str());
}

scalar Solver::maxFluidSpeed() const
{
    const std::size_t n = particles_.size();
    scalar vmax = 0;
#pragma omp parallel for schedule(static) reduction(max : vmax)
    for (std::size_t i = 0; i < n; ++i)
        if (particles_.isFluid(i)) vmax = std::max(vmax, particles_.velocity[i].norm());
    return vmax;
}

scalar Solver::stableDeltaT(scalar maxCo) const
{
    return stableTimeStep(maxFluidSpeed(), properties_.L0, properties_.nu, maxCo);
}

} // namespace mps::solver
