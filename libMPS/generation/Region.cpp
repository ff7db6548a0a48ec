#include "generation/Region.hpp"

#include <cmath>
#include <string>

namespace mps::generation {

RegionTable& regionTypes()
{
    static RegionTable table("region type");
    return table;
}

RegionBox readBox(const io::Dictionary& dict, const word& name, const RegionSetup& setup)
{
    const RegionBox box{dict.get<Vector>("min"), dict.get<Vector>("max")};
    for (int d = 0; d < setup.dimension; ++d)
    {
        if (box.max[d] <= box.min[d])
            dict.fatal("region " + name + " is empty: max must exceed min in every direction",
                       dict.entry("max").line);
        const scalar cells = (box.max[d] - box.min[d]) / setup.L0;
        if (std::abs(cells - std::round(cells)) > 1e-6 * std::max(1.0, cells))
            ioWarning("region " + name + ": its size is not a whole number of L0 (" +
                          std::to_string(cells) + " in direction " + std::to_string(d) +
                          "); rounded to " + std::to_string(std::lround(cells)),
                      dict.file(), dict.entry("max").line);
    }
    return box;
}

} // namespace mps::generation
