#include "functionObjects/FunctionObject.hpp"

#include "functionObjects/FreeSurfaceStatistics.hpp"
#include "functionObjects/Probes.hpp"
#include "functionObjects/SurgeFront.hpp"
#include "functionObjects/WaterHeight.hpp"

#include <iostream>

namespace mps::functionObjects {

FunctionObject::FunctionObject(const word& name, const io::Dictionary& dict, const RunInfo& run)
    : run_(run), name_(name), schedule_(dict, "timeStep", 1, true)
{
    schedule_.start(run.time.value());
}

void FunctionObject::execute(const ParticleSet& particles, bool solutionWritten)
{
    if (schedule_.due(run_.time.value(), run_.time.timeIndex(), solutionWritten)) write(particles);
}

std::filesystem::path FunctionObject::outputDirectory() const
{
    const auto dir = run_.caseDir.path("postProcessing") / name_ / run_.time.startTimeName();
    std::filesystem::create_directories(dir);
    return dir;
}

const std::vector<word>& FunctionObjectList::types()
{
    static const std::vector<word> list{"probes", "surgeFront", "waterHeight",
                                        "freeSurfaceStatistics"};
    return list;
}

FunctionObjectList::FunctionObjectList(const io::Dictionary& controlDict, const RunInfo& run)
{
    const io::Dictionary* functions = controlDict.findDict("functions");
    if (!functions) return;
    for (const auto& name : functions->keys())
    {
        const io::Dictionary& dict = functions->subDict(name);
        const word type = dict.getWord("type", types());
        std::cout << "Selecting function object " << name << " of type " << type << std::endl;
        if (type == "probes")
            objects_.push_back(std::make_unique<Probes>(name, dict, run));
        else if (type == "surgeFront")
            objects_.push_back(std::make_unique<SurgeFront>(name, dict, run));
        else if (type == "waterHeight")
            objects_.push_back(std::make_unique<WaterHeight>(name, dict, run));
        else
            objects_.push_back(std::make_unique<FreeSurfaceStatistics>(name, dict, run));
    }
}

void FunctionObjectList::execute(const ParticleSet& particles, bool solutionWritten)
{
    for (auto& object : objects_) object->execute(particles, solutionWritten);
}

} // namespace mps::functionObjects
