#include "functionObjects/SurgeFront.hpp"

#include "core/Vertical.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <string>

namespace mps::functionObjects {

namespace {
const bool added = functionObjects().add<SurgeFront>("surgeFront");
}

SurgeFront::SurgeFront(const io::Dictionary& dict, const word& name, const RunInfo& run)
    : FunctionObject(dict, name, run)
{
    dict.checkKeywords({"type", "writeControl", "writeInterval", "floor", "height",
                        "minNumberDensity", "direction"});
    // the direction the front runs: (1 0 0) (the default), (-1 0 0), or (0 +-1 0) in 3-D
    const Vector direction = dict.getOrDefault<Vector>("direction", Vector::UnitX());
    vertical_ = verticalAxis(run.kernel.dimension());
    axis_ = -1;
    for (int d = 0; d < run.kernel.dimension(); ++d)
        if (d != vertical_ && std::abs(direction[d]) == 1 && direction.norm() == 1) axis_ = d;
    if (axis_ < 0)
        dict.fatal("surgeFront direction must be a horizontal axis: (1 0 0) or (-1 0 0)" +
                       std::string(vertical_ == 2 ? ", (0 1 0) or (0 -1 0)" : ""),
                   dict.entry("direction").line);
    sign_ = direction[axis_] > 0 ? 1 : -1;
    floor_ = dict.getOrDefault<scalar>("floor", 0);
    height_ = dict.getOrDefault<scalar>("height", 2) * run.kernel.L0();
    minNumberDensity_ = dict.getOrDefault<scalar>("minNumberDensity", 0.5) * run.kernel.n0();
    if (!writesOutput()) return;
    file_.open(outputDirectory() / "surgeFront.dat");
    const char* axisName = axis_ == 0 ? "x" : "y";
    file_ << "# front: " << (sign_ > 0 ? "largest " : "smallest ") << axisName
          << " of fluid within " << height_ << " m of the floor "
          << (vertical_ == 1 ? "y" : "z") << " = " << floor_
          << " with n >= " << minNumberDensity_ << "\n# Time front\n";
}

scalar SurgeFront::front(const ParticleSet& particles, scalar floor, scalar height,
                         scalar minNumberDensity, int vertical, int axis, int sign)
{
    return sign * furthest(particles, floor, height, minNumberDensity, vertical, axis, sign);
}

scalar SurgeFront::furthest(const ParticleSet& particles, scalar floor, scalar height,
                            scalar minNumberDensity, int vertical, int axis, int sign)
{
    scalar x = std::numeric_limits<scalar>::lowest();
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!particles.isFluid(i)) continue;
        const Vector& r = particles.position[i];
        if (r[vertical] - floor > height || particles.numberDensity[i] < minNumberDensity) continue;
        x = std::max(x, sign * r[axis]);
    }
    return x;
}

void SurgeFront::write(const ParticleSet& particles)
{
    // max: the front is the furthest particle, and the furthest over all the particles is the
    // furthest of each rank's furthest (the lowest scalar on a rank with none)
    const scalar x = run_.comm.max(
        furthest(particles, floor_, height_, minNumberDensity_, vertical_, axis_, sign_));
    if (!writesOutput()) return;
    file_ << std::setprecision(10) << run_.time.value() << ' ' << sign_ * x << std::endl;
}

} // namespace mps::functionObjects
