#pragma once
// The kernel as the method uses it: one weight function, an effective radius for each of
// number density, gradient and Laplacian, and their lattice reference values.
//   re_n, re_grad, re_lap   effective radii (default 2.1 L0 each, Wu et al. 2014 §3.1)
//   n0_n, n0_grad, n0_lap   reference number densities (eq. 8) for each radius
//   lambda                  Laplacian coefficient (eq. 11) for re_lap

#include "kernel/KernelReference.hpp"
#include "neighbours/NeighbourList.hpp"

#include <memory>

namespace mps::kernel {

/// Weights of every neighbour pair, one array per effective radius.
struct PairWeights
{
    std::vector<scalar> numberDensity;
    std::vector<scalar> gradient;
    std::vector<scalar> laplacian;
};

/// Weight function, radii and reference values; computed once, before the time loop.
class Kernel
{
public:
    /// Radii are given in metres.
    Kernel(std::unique_ptr<WeightFunction> w, scalar reNumberDensity, scalar reGradient,
           scalar reLaplacian, scalar L0, int dimension);

    const WeightFunction& weight() const { return *w_; }
    scalar reNumberDensity() const { return reN_; }
    scalar reGradient() const { return reGrad_; }
    scalar reLaplacian() const { return reLap_; }
    scalar maxRadius() const;
    int dimension() const { return dimension_; }
    scalar L0() const { return L0_; }

    scalar n0() const { return n0_; }                 ///< for number density and the PPE source
    scalar n0Gradient() const { return n0Grad_; }     ///< for eq. (9)
    scalar n0Laplacian() const { return n0Lap_; }     ///< for eq. (10)
    scalar lambda() const { return lambda_; }         ///< for eq. (10)

    /// Evaluate w for every pair of list at each radius.
    void weigh(const NeighbourList& list, PairWeights& weights) const;

private:
    std::unique_ptr<WeightFunction> w_;
    scalar reN_, reGrad_, reLap_, L0_;
    int dimension_;
    scalar n0_, n0Grad_, n0Lap_, lambda_;
};

} // namespace mps::kernel
