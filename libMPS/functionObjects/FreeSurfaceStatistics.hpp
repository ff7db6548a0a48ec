#pragma once
// How many fluid particles are flagged as free surface, and how many of those are interior
// particles wrongly flagged: deeper than `depth` below the local surface height, the highest
// fluid particle within one L0 horizontally (a single-valued surface, as in a tank at rest;
// heights along y in 2-D, z in 3-D).
// Output: postProcessing/<name>/<startTime>/freeSurfaceStatistics.dat
// (columns: time, fluid, surface, misflagged).
// Decomposed: the column tops are the largest of the ranks', the counts summed over the ranks.

#include "functionObjects/FunctionObject.hpp"

#include <fstream>

namespace mps::functionObjects {

/// freeSurfaceStatistics { type freeSurfaceStatistics; depth 3; }  (depth in units of L0)
class FreeSurfaceStatistics : public FunctionObject
{
public:
    FreeSurfaceStatistics(const io::Dictionary& dict, const word& name, const RunInfo& run);
    void write(const ParticleSet& particles) override;

private:
    scalar depth_;
    std::ofstream file_;
};

} // namespace mps::functionObjects
