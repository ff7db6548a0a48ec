#include "solver/PressureScheme.hpp"

#include <iostream>

namespace mps::solver {

PressureSchemeTable& pressureSchemes()
{
    static PressureSchemeTable table("pressure scheme");
    return table;
}

std::unique_ptr<PressureScheme> selectPressureScheme(const io::Dictionary& solution,
                                                     FlowState& flow)
{
    const io::Dictionary dict = solution.subDictOrEmpty("pressureScheme");
    pressureSchemes().checkKeywords(dict, {"model"});
    return pressureSchemes().select(dict, "model", io::Default{"semiImplicit"}, solution, flow);
}

void reportUnused(const word& scheme, const io::Dictionary& dict,
                  const std::vector<std::string>& keywords)
{
    std::string unused;
    for (const auto& keyword : keywords)
        if (dict.found(keyword)) unused += (unused.empty() ? "" : ", ") + keyword;
    if (!unused.empty())
        std::cout << "    not used by pressureScheme " << scheme << ": " << unused << " ("
                  << dict.name() << ")" << std::endl;
}

} // namespace mps::solver
