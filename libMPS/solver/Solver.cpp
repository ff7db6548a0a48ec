#include "solver/Solver.hpp"

#include "core/Error.hpp"
#include "solver/TimeStepControl.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace mps::solver {

namespace {

io::Dictionary readSolution(const io::Case& caseDir)
{
    io::Dictionary solution = caseDir.readDict("system/mpsSolution");
    solution.checkKeywords({"pressureScheme", "pressure", "freeSurface", "collision",
                            "wallRepulsion", "wallPressure", "shifting", "reorderInterval"});
    return solution;
}

} // namespace

Solver::Solver(const io::Case& caseDir, ParticleSet particles, Execution execution,
               scalar startTime)
    : solution_(readSolution(caseDir)),
      flow_(caseDir, std::move(particles), execution, startTime, solution_), time_(startTime)
{
    reorderInterval_ = solution_.getOrDefault<label>("reorderInterval", 10);
    if (reorderInterval_ < 0)
        solution_.fatal("reorderInterval must be 0 (never) or a number of steps",
                        solution_.entry("reorderInterval").line);
    escaped_ = flow_.sumOverRanks(flow_.particles.count(ParticleType::inactive));
    scheme_ = selectPressureScheme(solution_, flow_);
}

void Solver::step(scalar dt, label timeIndex)
{
    reorder(timeIndex);
    distribute();
    scheme_->advance(time_, dt);
    time_ += dt;
    collect();
    removeEscaped();
    checkSolution(dt);
}

// Sorting by cell changes no physics, only where each particle sits in memory.
void Solver::reorder(label timeIndex)
{
    if (reorderInterval_ == 0 || timeIndex % reorderInterval_ != 0) return;
    PhaseTimer::Scope scope(flow_.timer, "reordering");
    flow_.cellList.cellOrder(flow_.particles, flow_.kernel.maxRadius(), order_);
    flow_.particles.permute(order_, reorderScratch_);
}

void Solver::writeState(const std::filesystem::path& uniform) const
{
    flow_.movingWalls.writeBodies(uniform);
}

void Solver::restoreState(const std::filesystem::path& uniform)
{
    flow_.movingWalls.readBodies(uniform);
    flow_.moveWalls(time_); // where the restored bodies have their walls, bit for bit
}

void Solver::removeEscaped()
{
    const std::size_t n = flow_.particles.size();
    label now = 0;
#pragma omp parallel for schedule(static) reduction(+ : now)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!flow_.particles.isFluid(i)) continue;
        if (flow_.domain.contains(flow_.particles.position[i])) continue;
        flow_.particles.type[i] = ParticleType::inactive;
        flow_.particles.velocity[i].setZero();
        flow_.particles.pressure[i] = 0;
        flow_.particles.freeSurface[i] = 0;
        ++now;
    }
    now = flow_.sumOverRanks(now);
    if (now > 0)
    {
        escaped_ += now;
        std::cout << "Deactivated " << now << " particle(s) leaving the domain (" << escaped_
                  << " in all)" << std::endl;
        if (fluidParticles() == 0)
            throw FatalError("no fluid particle is left: all " + std::to_string(escaped_) +
                             " have left the domain (constant/particleProperties, domain)");
    }
}

void Solver::checkSolution(scalar dt) const
{
    if (flow_.parallel)
        parallel::agreeOnErrors(flow_.parallel->communicator(), [&] { checkSolutionHere(dt); });
    else
        checkSolutionHere(dt);
}

void Solver::checkSolutionHere(scalar dt) const
{
    const ParticleSet& particles = flow_.particles;
    // a particle that jumps further than the kernel radius in one step has run away; the
    // first such particle (lowest index) is reported, whatever the number of threads
    const scalar limit = flow_.kernel.maxRadius() / dt;
    const std::size_t n = particles.size();
    std::size_t first = n;
#pragma omp parallel for schedule(static) reduction(min : first)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!particles.isFluid(i)) continue;
        const Vector& r = particles.position[i];
        const Vector& v = particles.velocity[i];
        const bool finite = r.allFinite() && v.allFinite() && std::isfinite(particles.pressure[i]);
        if (!finite || v.norm() > limit) first = std::min(first, i);
    }
    if (first == n) return;
    const Vector& r = particles.position[first];
    const Vector& v = particles.velocity[first];
    const bool finite = r.allFinite() && v.allFinite() && std::isfinite(particles.pressure[first]);
    std::ostringstream s;
    s << "the solution has diverged: particle id " << particles.id[first] << " at (" << r.x()
      << " " << r.y() << " " << r.z() << ") has velocity (" << v.x() << " " << v.y() << " "
      << v.z() << ")" << (finite ? " faster than re/dt = " + std::to_string(limit) + " m/s"
                                 : " (not finite)");
    throw FatalError(s.str());
}

scalar Solver::maxFluidSpeed() const
{
    const std::size_t n = flow_.particles.size();
    scalar vmax = 0;
#pragma omp parallel for schedule(static) reduction(max : vmax)
    for (std::size_t i = 0; i < n; ++i)
        if (flow_.particles.isFluid(i)) vmax = std::max(vmax, flow_.particles.velocity[i].norm());
    return flow_.maxOverRanks(vmax);
}

label Solver::fluidParticles() const
{
    return flow_.sumOverRanks(flow_.particles.count(ParticleType::fluid));
}

label Solver::surfaceParticles() const
{
    return flow_.sumOverRanks(static_cast<label>(
        std::count(flow_.particles.freeSurface.begin(), flow_.particles.freeSurface.end(), 1)));
}

void Solver::redistribute(const ParticleSet& all)
{
    if (!flow_.parallel) return;
    PhaseTimer::Scope scope(flow_.timer, "halo exchange");
    flow_.particles = flow_.parallel->redecompose(all);
}

// parallel: the particles that crossed into another box go to its rank; the halo is built
void Solver::distribute()
{
    if (!flow_.parallel) return;
    PhaseTimer::Scope scope(flow_.timer, "halo exchange");
    flow_.parallel->startStep(flow_.particles);
}

// parallel: the ghosts are dropped, the particles are this rank's own again
void Solver::collect()
{
    if (flow_.parallel) flow_.parallel->endStep(flow_.particles);
}

scalar Solver::stableDeltaT(scalar maxCo) const
{
    return stableTimeStep(maxFluidSpeed(), flow_.properties.L0, flow_.properties.nu, maxCo);
}

} // namespace mps::solver
