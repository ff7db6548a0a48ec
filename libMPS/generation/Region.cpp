#include "generation/Region.hpp"

#include "generation/Transform.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace mps::generation {

RegionTable& regionTypes()
{
    static RegionTable table("region type");
    return table;
}

RegionBox readBox(const io::Dictionary& dict, const word& name, const RegionSetup& setup)
{
    const Transform transform(dict);
    if (transform.rotates())
        dict.fatal("region " + name + ": a box cannot be rotated (use a polygon, or a surface " +
                       "file of type surfaceSolid, surfaceWall or surfaceFluid)",
                   dict.subDict("transform").entry("rotate").line);
    RegionBox box{transform(dict.get<Vector>("min")), transform(dict.get<Vector>("max"))};
    const Lattice& lattice = setup.lattice;
    const scalar L0 = lattice.L0;
    for (int d = 0; d < lattice.dimension; ++d)
    {
        if (box.max[d] <= box.min[d])
            dict.fatal("region " + name + " is empty: max must exceed min in every direction",
                       dict.entry("max").line);
        const scalar cells = (box.max[d] - box.min[d]) / L0;
        bool moved = false;
        if (std::abs(cells - std::round(cells)) > 1e-6 * std::max(1.0, cells))
        {
            ioWarning("region " + name + ": its size is not a whole number of L0 (" +
                          std::to_string(cells) + " in direction " + std::to_string(d) +
                          "); rounded to " + std::to_string(std::lround(cells)),
                      dict.file(), dict.entry("max").line);
            moved = true;
        }
        // min on the nearest lattice line (it is kept as given when it lies on one)
        const scalar line = lattice.origin[d] + lattice.nearestLine(box.min[d], d) * L0;
        if (std::abs(box.min[d] - line) > 1e-6 * L0)
        {
            std::ostringstream message;
            message << "region " << name << ": min is not on the lattice (latticeOrigin "
                    << formatPoint(lattice.origin, 3) << ", L0 " << L0 << ") in direction " << d
                    << "; moved by " << line - box.min[d] << " to " << line;
            ioWarning(message.str(), dict.file(), dict.entry("min").line);
            box.min[d] = line;
            moved = true;
        }
        if (moved) box.max[d] = box.min[d] + std::lround(cells) * L0;
    }
    return box;
}

} // namespace mps::generation
