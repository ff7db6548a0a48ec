// mpsToVTK: converts the time directories of a case to VTK/ (.vtp per time, .pvd series),
// as foamToVTK does for a mesh case.

#include "core/ArgList.hpp"
#include "core/Error.hpp"
#include "io/Case.hpp"
#include "io/TimeDirectory.hpp"
#include "io/TimeSelector.hpp"
#include "io/VTKWriter.hpp"
#include "motion/MovingWalls.hpp"

#include <iostream>
#include <limits>

int main(int argc, char* argv[])
{
    return mps::runGuarded([&] {
        mps::ArgList args("mpsToVTK", "Write the particles of each time directory as VTK PolyData "
                                      "(.vtp) with a ParaView collection (.pvd).");
        mps::io::TimeSelector::addOptions(args);
        if (!args.parse(argc, argv)) return 0;
        mps::printBanner(args);

        const mps::io::Case caseDir(args.casePath());
        const auto times = mps::io::TimeSelector::fromArgs(args).selectTimes(caseDir.root());
        mps::io::VTKWriter writer(caseDir.root(), std::numeric_limits<double>::max());
        writer.setMovingParts(mps::motion::movingPartOfId(caseDir));
        for (const auto& t : times)
        {
            const mps::ParticleSet particles = mps::io::readTimeDirectory(caseDir.root(), t.name);
            const auto state = mps::io::readTimeState(caseDir.root(), t.name, t.value);
            std::cout << "Time: " << t.name << "  (" << particles.size() << " particles)"
                      << std::endl;
            writer.write(particles, t.value, state.index);
        }
        std::cout << "Wrote " << writer.pvdPath().string() << "\n\nEnd\n" << std::endl;
        return 0;
    });
}
