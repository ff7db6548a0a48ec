#include "kernel/WeightFunction.hpp"

#include <algorithm>

namespace mps::kernel {

const std::vector<word>& WeightFunction::names()
{
    static const std::vector<word> list{"koshizukaOka", "linear"};
    return list;
}

std::unique_ptr<WeightFunction> WeightFunction::New(const word& name)
{
    if (name == "linear") return std::make_unique<LinearWeight>();
    return std::make_unique<KoshizukaOkaWeight>();
}

scalar KoshizukaOkaWeight::operator()(scalar r, scalar re) const
{
    if (r >= re) return 0;
    return re / std::max(r, 1e-3 * re) - 1;
}

scalar LinearWeight::operator()(scalar r, scalar re) const
{
    if (r >= re) return 0;
    return 1 - r / re;
}

} // namespace mps::kernel
