#pragma once
// MPS weight functions w(r; re).
//   koshizukaOka: w = re/r - 1          for r < re   [Koshizuka & Oka 1996; Wu et al. 2014, §3.1]
//   linear:       w = (re - r)/re       for r < re   [Wu et al. 2014, eq. 7 as printed]
// Both vanish at and beyond re. See docs/method.md for why the first is the default.

#include "core/Types.hpp"

#include <memory>
#include <vector>

namespace mps::kernel {

/// A weight function of distance r with effective radius re.
class WeightFunction
{
public:
    virtual ~WeightFunction() = default;
    virtual scalar operator()(scalar r, scalar re) const = 0;
    virtual word name() const = 0;

    /// Select by name; an unknown name is reported by the caller's dictionary.
    static std::unique_ptr<WeightFunction> New(const word& name);
    static const std::vector<word>& names();
};

/// w = re/r - 1. Singular at r = 0: r is bounded below by 1e-3 re (w <= 999) so that two
/// coincident particles give a large, finite weight.
class KoshizukaOkaWeight : public WeightFunction
{
public:
    scalar operator()(scalar r, scalar re) const override;
    word name() const override { return "koshizukaOka"; }
};

/// w = 1 - r/re: the form printed as eq. (7) of Wu et al. 2014.
class LinearWeight : public WeightFunction
{
public:
    scalar operator()(scalar r, scalar re) const override;
    word name() const override { return "linear"; }
};

} // namespace mps::kernel
