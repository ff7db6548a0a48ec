#pragma once
// Water-level gauges: at each gauge, the height above the floor of the highest fluid
// particle within L0 of it horizontally (2-D: gauges at x, a band |x - xg| < L0; 3-D: gauges
// at (x y), a column |x - xg|, |y - yg| < L0; heights along y in 2-D, z in 3-D) that belongs
// to the body of water (number density at least minNumberDensity n0, which leaves out
// spray), plus half a spacing (a particle stands for the water up to L0/2 above its centre).
// 0 when the gauge is dry. Decomposed: the largest of the ranks' heights.
// Output postProcessing/<name>/<startTime>/waterHeight.dat (columns: time, one per gauge).

#include "functionObjects/FunctionObject.hpp"

#include <fstream>

namespace mps::functionObjects {

/// waterHeight { type waterHeight; gauges (2.725 2.228); floor 0; minNumberDensity 0.5; }
/// (3-D: gauges ((2.724 0.5 0) (0.5 0.5 0)); the vertical component is ignored)
class WaterHeight : public FunctionObject
{
public:
    WaterHeight(const io::Dictionary& dict, const word& name, const RunInfo& run);
    void write(const ParticleSet& particles) override;
    /// The water height at gauge by the definition above (0 when dry).
    static scalar height(const ParticleSet& particles, const Vector& gauge, scalar floor,
                         scalar minNumberDensity, scalar L0, int dimension);

private:
    std::vector<Vector> gauges_; ///< horizontal positions (vertical component 0)
    int dimension_;
    scalar floor_, minNumberDensity_;
    std::ofstream file_;
};

} // namespace mps::functionObjects
