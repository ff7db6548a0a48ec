// createParticles: reads system/createParticlesDict and writes the initial particles to 0/,
// and the surfaces of the surface regions as drawn to VTK/surfaces/<region>.vtp (for paraMPS).

#include "core/ArgList.hpp"
#include "core/Error.hpp"
#include "generation/ParticleGenerator.hpp"
#include "generation/Region.hpp"
#include "io/Case.hpp"
#include "io/TimeDirectory.hpp"
#include "motion/MovingWalls.hpp"
#include "solver/PhysicalProperties.hpp"

#include <filesystem>
#include <iostream>

int main(int argc, char* argv[])
{
    return mps::runGuarded([&] {
        mps::ArgList args("createParticles",
                          "Create the initial particles of a case from system/createParticlesDict "
                          "and write them to the 0 directory.");
        args.addOption("listModels", "", "List the region types of createParticlesDict, and exit");
        if (!args.parse(argc, argv)) return 0;
        if (args.found("listModels"))
        {
            const auto& types = mps::generation::regionTypes();
            std::cout << types.family() << " ";
            for (const auto& name : types.names()) std::cout << ' ' << name;
            std::cout << '\n';
            return 0;
        }
        mps::printBanner(args);

        const mps::io::Case caseDir(args.casePath());
        const mps::solver::PhysicalProperties properties =
            mps::solver::readPhysicalProperties(caseDir);
        const mps::io::Dictionary dict = caseDir.readDict("system/createParticlesDict");

        std::cout << "Creating particles with L0 = " << properties.L0 << " m in "
                  << properties.dimension << "-D\n";
        std::vector<mps::generation::ParticleRegion> regions;
        const mps::ParticleSet particles = mps::generation::generateParticles(
            dict, properties.L0, properties.dimension, properties.rho, properties.g, std::cout,
            caseDir.root() / "VTK" / "surfaces", &regions);

        mps::motion::checkBodiesStartClear(caseDir, regions, properties.L0);
        std::cout << "Particles: " << particles.count(mps::ParticleType::fluid) << " fluid, "
                  << particles.count(mps::ParticleType::wall) << " wall, "
                  << particles.count(mps::ParticleType::dummy) << " dummy, " << particles.size()
                  << " in all\n";

        auto format = mps::io::WriteFormat::ascii;
        if (caseDir.exists("system/controlDict"))
        {
            const auto control = caseDir.readDict("system/controlDict");
            if (control.getWordOrDefault("writeFormat", {"ascii", "binary"}, "ascii") == "binary")
                format = mps::io::WriteFormat::binary;
        }
        // which particles each region made, for what acts on a region by name (forces)
        mps::generation::writeParticleRegions(caseDir, regions);
        std::cout << "Writing 0 and constant/particleRegions" << std::endl;
        mps::io::writeTimeDirectory(caseDir.root(), "0", particles, {0, 0, 0}, format, 8);
        std::cout << "\nEnd\n" << std::endl;
        return 0;
    });
}
