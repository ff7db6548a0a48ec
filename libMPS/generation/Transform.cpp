#include "generation/Transform.hpp"

#include <cmath>
#include <numbers>

namespace mps::generation {

Transform::Transform(const io::Dictionary& region)
{
    if (!region.found("transform")) return;
    const io::Dictionary& dict = region.subDict("transform");
    dict.checkKeywords({"scale", "rotate", "translate"});
    scale_ = dict.getOrDefault<scalar>("scale", 1.0);
    if (!(scale_ > 0))
        dict.fatal("scale must be positive in dictionary \"" + dict.name() + "\"",
                   dict.entry("scale").line);
    if (dict.found("rotate"))
    {
        const auto [axis, degrees] = dict.get<std::pair<Vector, scalar>>("rotate");
        if (axis.norm() == 0)
            dict.fatal("rotate needs a non-zero axis, as in rotate ((0 0 1) 90);",
                       dict.entry("rotate").line);
        rotation_ = Eigen::AngleAxisd(degrees * std::numbers::pi / 180, axis.normalized())
                        .toRotationMatrix();
        rotates_ = std::fmod(degrees, 360.0) != 0;
    }
    translation_ = dict.getOrDefault<Vector>("translate", Vector::Zero());
}

} // namespace mps::generation
