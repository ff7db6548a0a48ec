#pragma once
// The surge front of a dam break: the largest x (direction (1 0 0), the default; (-1 0 0) the
// smallest x; (0 +-1 0) along y in 3-D) of the fluid particles within `height` of the floor
// (heights along y in 2-D, z in 3-D) that belong to the body of water (number density at
// least minNumberDensity n0, which leaves out isolated spray). Output
// postProcessing/<name>/<startTime>/surgeFront.dat (columns: time, front).
// Decomposed: the largest over the ranks of sign x (the furthest along the direction).

#include "functionObjects/FunctionObject.hpp"

#include <fstream>

namespace mps::functionObjects {

/// surgeFront { type surgeFront; floor 0; height 2; minNumberDensity 0.5; direction (1 0 0); }
/// (height in units of L0, minNumberDensity a fraction of n0)
class SurgeFront : public FunctionObject
{
public:
    SurgeFront(const io::Dictionary& dict, const word& name, const RunInfo& run);
    void write(const ParticleSet& particles) override;
    /// The front position by the definition above (-sign x the largest scalar if no particle
    /// qualifies): the coordinate along axis (0 x, 1 y) furthest towards sign (+1, -1);
    /// vertical: the axis heights are measured along (1 in 2-D, 2 in 3-D).
    static scalar front(const ParticleSet& particles, scalar floor, scalar height,
                        scalar minNumberDensity, int vertical, int axis = 0, int sign = 1);
    /// sign x front: the largest of sign r_i[axis] over the particles that qualify (the
    /// lowest scalar if none does).
    static scalar furthest(const ParticleSet& particles, scalar floor, scalar height,
                           scalar minNumberDensity, int vertical, int axis, int sign);

private:
    scalar floor_, height_, minNumberDensity_;
    int vertical_, axis_ = 0, sign_ = 1;
    std::ofstream file_;
};

} // namespace mps::functionObjects
