#include "kernel/Kernel.hpp"

#include <algorithm>

namespace mps::kernel {

Kernel::Kernel(std::unique_ptr<WeightFunction> w, scalar reNumberDensity, scalar reGradient,
               scalar reLaplacian, scalar L0, int dimension)
    : w_(std::move(w)), reN_(reNumberDensity), reGrad_(reGradient), reLap_(reLaplacian), L0_(L0),
      dimension_(dimension)
{
    n0_ = latticeReference(*w_, reN_, L0, dimension).n0;
    n0Grad_ = latticeReference(*w_, reGrad_, L0, dimension).n0;
    const LatticeReference lap = latticeReference(*w_, reLap_, L0, dimension);
    n0Lap_ = lap.n0;
    lambda_ = lap.lambda;
}

scalar Kernel::maxRadius() const { return std::max({reN_, reGrad_, reLap_}); }

void Kernel::weigh(const NeighbourList& list, PairWeights& weights) const
{
    const std::size_t pairs = list.pairs();
    weights.numberDensity.resize(pairs);
    weights.gradient.resize(pairs);
    weights.laplacian.resize(pairs);
    const WeightFunction& w = *w_;
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < pairs; ++k)
    {
        const scalar r = list.distance[k];
        const scalar wN = w(r, reN_);
        weights.numberDensity[k] = wN;
        // equal radii (the usual 2.1 L0 for all three) share one evaluation
        weights.gradient[k] = reGrad_ == reN_ ? wN : w(r, reGrad_);
        weights.laplacian[k] = reLap_ == reN_ ? wN : w(r, reLap_);
    }
}

} // namespace mps::kernel
