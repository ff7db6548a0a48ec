#include "functionObjects/PostProcess.hpp"

#include "functionObjects/FunctionObject.hpp"
#include "io/Time.hpp"
#include "io/TimeDirectory.hpp"
#include "kernel/KernelSetup.hpp"
#include "motion/MovingWalls.hpp"
#include "solver/PhysicalProperties.hpp"

#include <filesystem>
#include <iostream>
#include <optional>

namespace mps::functionObjects {

int postProcess(const io::Case& caseDir, const std::optional<word>& func,
                const io::TimeSelector& times)
{
    const auto selected = times.selectTimes(caseDir.root());

    // the function objects need L0, n0 and the radii: the kernel as the solver builds it
    const auto properties = solver::readPhysicalProperties(caseDir);
    const kernel::Kernel kernel = kernel::readKernel(caseDir.readDict("system/mpsSchemes"),
                                                     properties.L0, properties.dimension);

    // start at the first saved time, not where controlDict's startFrom would resume a run,
    // so that the output goes to postProcessing/<name>/<first time>/
    std::cout << "\nCreate time\n" << std::endl;
    io::Time time(caseDir, selected.front());
    // the floating bodies, for what reports them: their state read with each time
    std::optional<motion::MovingWalls> walls;
    if (std::filesystem::exists(caseDir.path("constant/motionProperties")))
        walls.emplace(caseDir, io::readTimeDirectory(caseDir.root(), selected.front().name),
                      motion::MovingWalls::BodyContext{kernel, properties.rho, properties.nu,
                                                       properties.g});
    const RunInfo run{caseDir, time, kernel, {}, walls ? &*walls : nullptr};
    FunctionObjectList functions(time.controlDict(), run, func);
    if (functions.size() == 0)
    {
        std::cout << "\nNo function objects in system/controlDict functions { }: nothing to do\n"
                  << std::endl;
        return 0;
    }

    for (const auto& t : selected)
    {
        const ParticleSet particles = io::readTimeDirectory(caseDir.root(), t.name);
        const auto state = io::readTimeState(caseDir.root(), t.name, t.value);
        time.restore(state.value, state.index, state.deltaT);
        // the 0 directory's bodies are as the case defines them; a later time holds their state
        if (walls && walls->hasBodies() && t.value > 0)
            walls->readBodies(caseDir.root() / t.name / "uniform");
        std::cout << "\nTime = " << t.name << "  (" << particles.size() << " particles)"
                  << std::endl;
        functions.write(particles);
    }
    std::cout << "\nPost-processed " << selected.size() << " time(s) with " << functions.size()
              << " function object(s)\n" << std::endl;
    return 0;
}

void addPostProcessOptions(ArgList& args)
{
    args.addOption("func", "name", "Only the entry <name> of controlDict's functions { }");
    io::TimeSelector::addOptions(args);
}

int postProcess(const io::Case& caseDir, const ArgList& args)
{
    const auto func = args.found("func") ? std::optional<word>(args.value("func")) : std::nullopt;
    return postProcess(caseDir, func, io::TimeSelector::fromArgs(args));
}

} // namespace mps::functionObjects
