#include "functionObjects/WaterHeight.hpp"

#include "core/Vertical.hpp"

#include <cmath>
#include <iomanip>

namespace mps::functionObjects {

namespace {
const bool added = functionObjects().add<WaterHeight>("waterHeight");
}

WaterHeight::WaterHeight(const io::Dictionary& dict, const word& name, const RunInfo& run)
    : FunctionObject(dict, name, run)
{
    dict.checkKeywords({"type", "writeControl", "writeInterval", "gauges", "floor",
                        "minNumberDensity"});
    dimension_ = run.kernel.dimension();
    if (dimension_ == 2)
        for (scalar x : dict.get<std::vector<scalar>>("gauges")) gauges_.push_back(Vector(x, 0, 0));
    else
        for (const Vector& r : dict.get<std::vector<Vector>>("gauges"))
            gauges_.push_back(Vector(r.x(), r.y(), 0));
    // a gauge is a vertical line: its height is not checked
    setPoints(gauges_, "gauge", dict, "gauges", dimension_ == 2 ? 1 : 2);
    floor_ = dict.getOrDefault<scalar>("floor", 0);
    minNumberDensity_ = dict.getOrDefault<scalar>("minNumberDensity", 0.5) * run.kernel.n0();
    if (!writesOutput()) return;
    file_.open(outputDirectory() / "waterHeight.dat");
    if (dimension_ == 2)
    {
        file_ << "# Gauges at x =";
        for (const Vector& g : gauges_) file_ << ' ' << g.x();
    }
    else
    {
        file_ << "# Gauges at (x y) =";
        for (const Vector& g : gauges_) file_ << " (" << g.x() << ' ' << g.y() << ')';
    }
    file_ << "\n# Time";
    for (std::size_t k = 0; k < gauges_.size(); ++k) file_ << " h" << k + 1;
    file_ << '\n';
}

scalar WaterHeight::height(const ParticleSet& particles, const Vector& gauge, scalar floor,
                           scalar minNumberDensity, scalar L0, int dimension)
{
    const int up = verticalAxis(dimension);
    scalar top = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!particles.isFluid(i) || particles.numberDensity[i] < minNumberDensity) continue;
        const Vector& r = particles.position[i];
        // within L0 of the gauge along each horizontal axis: a band (2-D), a column (3-D)
        bool near = true;
        for (int d = 0; d < dimension; ++d)
            if (d != up && std::abs(r[d] - gauge[d]) >= L0) near = false;
        if (near) top = std::max(top, r[up] - floor + 0.5 * L0);
    }
    return top;
}

void WaterHeight::write(const ParticleSet& particles)
{
    // max: a gauge's height is that of its highest particle, and the highest over all the
    // particles is the highest of each rank's highest (0, dry, on a rank with none there)
    std::vector<scalar> heights;
    for (const Vector& gauge : gauges_)
        heights.push_back(
            height(particles, gauge, floor_, minNumberDensity_, run_.kernel.L0(), dimension_));
    heights = run_.comm.max(std::move(heights));
    if (!writesOutput()) return;
    file_ << std::setprecision(10) << run_.time.value();
    for (const scalar h : heights) file_ << ' ' << h;
    file_ << std::endl;
}

} // namespace mps::functionObjects
