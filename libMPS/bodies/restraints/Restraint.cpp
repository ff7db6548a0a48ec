#include "bodies/restraints/Restraint.hpp"

namespace mps::bodies {

RestraintTable& restraints()
{
    static RestraintTable table("rigid-body restraint");
    return table;
}

std::vector<std::unique_ptr<Restraint>> readRestraints(const io::Dictionary& coeffs)
{
    std::vector<std::unique_ptr<Restraint>> list;
    if (!coeffs.found("restraints")) return list;
    const io::Dictionary& dict = coeffs.subDict("restraints");
    for (const std::string& name : dict.keys())
    {
        if (!dict.isDict(name))
            dict.fatal("entry " + name + " is not a restraint: each is a dictionary "
                       "{ sixDoFRigidBodyMotionRestraint <word>; ... }",
                       dict.entry(name).line);
        list.push_back(restraints().select(dict.subDict(name), "sixDoFRigidBodyMotionRestraint"));
    }
    return list;
}

scalar readCoefficient(const io::Dictionary& dict, const std::string& keyword,
                       std::optional<scalar> fallback)
{
    if (fallback && !dict.found(keyword)) return *fallback;
    const scalar value = dict.get<scalar>(keyword);
    if (!(value >= 0)) dict.fatal(keyword + " must not be negative", dict.entry(keyword).line);
    return value;
}

} // namespace mps::bodies
