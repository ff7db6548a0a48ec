#include "solver/FlowState.hpp"

#include "core/Error.hpp"
#include "kernel/KernelSetup.hpp"
#include "operators/GradientModel.hpp"

#include <algorithm>
#include <iostream>

namespace mps::solver {

namespace {

io::Dictionary readSchemes(const io::Case& caseDir)
{
    io::Dictionary d = caseDir.readDict("system/mpsSchemes");
    std::vector<std::string> keywords{"kernel", "effectiveRadius", "positionUpdate", "laplacian",
                                      "gradient"};
    for (const auto& name : operators::laplacianModels().names())
        keywords.push_back(name + "Coeffs");
    for (const auto& name : operators::gradientModels().names())
        keywords.push_back(name + "Coeffs");
    d.checkKeywords(keywords);
    return d;
}

} // namespace

FlowState::FlowState(const io::Case& caseDir, ParticleSet all, Execution execution,
                     scalar startTime, const io::Dictionary& solution)
    : properties(readPhysicalProperties(caseDir)), particles(std::move(all)),
      schemes(readSchemes(caseDir)),
      kernel(kernel::readKernel(schemes, properties.L0, properties.dimension)),
      movingWalls(caseDir, particles,
                  motion::MovingWalls::BodyContext{kernel, properties.rho, properties.nu,
                                                   properties.g}),
      domain(Domain::read(caseDir, particles, movingWalls, 2 * kernel.maxRadius(),
                          properties.dimension)),
      cellList(properties.dimension)
{
    if (execution == Execution::parallel)
    {
        parallel = std::make_unique<parallel::ParallelRun>(caseDir, particles,
                                                           properties.dimension,
                                                           kernel.maxRadius());
        particles = parallel->owned(particles);
        std::cout << parallel->balance(particles) << std::endl;
    }
    laplacian = operators::laplacianModels().select(schemes, "laplacian",
                                                    io::Default{"KoshizukaOka1996"}, kernel);
    freeSurface = freeSurface::selectFreeSurface(solution.subDict("freeSurface"), kernel);
    wallPressure = boundaries::selectWallPressure(solution.subDictOrEmpty("wallPressure"),
                                                  properties.rho, properties.g);
    shifting = shifting::selectShifting(solution.subDictOrEmpty("shifting"), properties.L0);
    moveWalls(startTime);
}

void FlowState::findNeighbours()
{
    PhaseTimer::Scope scope(timer, "neighbour search");
    cellList.build(particles, kernel.maxRadius(), neighbours);
    kernel.weigh(neighbours, weights);
}

// the walls' velocity there is read by the viscous term, the PPE source, the collisions and
// the continuity equation; their acceleration by the dummies' pressure (g - a_wall)
void FlowState::moveWalls(scalar t)
{
    if (movingWalls.empty()) return;
    PhaseTimer::Scope scope(timer, "moving walls");
    movingWalls.moveTo(particles, t);
}

void FlowState::checkHaloMargin(const vectorField& start) const
{
    scalar moved = 0;
    for (std::size_t i = 0; i < ownedParticles(); ++i)
        if (particles.isFluid(i))
            moved = std::max(moved, (particles.position[i] - start[i]).norm());
    moved = maxOverRanks(moved);
    if (moved > parallel->margin())
        throw FatalError("a particle moved " + std::to_string(moved) +
                         " m in one step, more than the halo's margin of " +
                         std::to_string(parallel->margin()) + " m (0.25 re) that -parallel "
                         "allows: reduce deltaT or maxCo (system/controlDict)");
}

std::size_t FlowState::ownedParticles() const
{
    return parallel ? parallel->exchange().owned() : particles.size();
}

std::function<void(std::vector<scalar>&)> FlowState::rankSum() const
{
    if (!parallel) return {};
    return [this](std::vector<scalar>& values) {
        values = parallel->communicator().sum(std::move(values));
    };
}

label FlowState::sumOverRanks(label value) const
{
    return parallel ? parallel->communicator().sum(value) : value;
}

scalar FlowState::maxOverRanks(scalar value) const
{
    return parallel ? parallel->communicator().max(value) : value;
}

} // namespace mps::solver
