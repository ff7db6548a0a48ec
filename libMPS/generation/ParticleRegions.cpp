#include "generation/ParticleRegions.hpp"

#include "core/Error.hpp"

#include <fstream>

namespace mps::generation {

namespace {
constexpr std::array<const char*, 3> typeWords{"wall", "dummy", "fluid"};

int slot(ParticleType type)
{
    return type == ParticleType::wall ? 0 : type == ParticleType::dummy ? 1 : 2;
}
} // namespace

void ParticleIds::note(ParticleType type, label id)
{
    const int k = slot(type);
    if (count[k] == 0) first[k] = id;
    ++count[k];
}

bool ParticleIds::contains(ParticleType type, label id) const
{
    if (type == ParticleType::inactive) return false;
    const int k = slot(type);
    return id >= first[k] && id < first[k] + count[k];
}

void writeParticleRegions(const io::Case& caseDir, const std::vector<ParticleRegion>& regions)
{
    std::ofstream os(caseDir.path("constant/particleRegions"));
    os << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
       << "    location    \"constant\";\n    object      particleRegions;\n}\n"
       << "// written by createParticles: the particles of each region of createParticlesDict by\n"
       << "// their ids, (first count) for each type\n\nregions\n{\n";
    for (const ParticleRegion& r : regions)
    {
        os << "    " << r.name << " { type " << r.type << ";";
        for (int k = 0; k < 3; ++k)
            os << " " << typeWords[k] << " (" << r.ids.first[k] << " " << r.ids.count[k] << ");";
        os << " }\n";
    }
    os << "}\n";
}

std::vector<ParticleRegion> readParticleRegions(const io::Case& caseDir)
{
    if (!caseDir.exists("constant/particleRegions"))
        throw FatalError("cannot find constant/particleRegions in case \"" + caseDir.root().string() +
                         "\": it names the particles of each region; run createParticles");
    const io::Dictionary dict = caseDir.readDict("constant/particleRegions");
    const io::Dictionary& regions = dict.subDict("regions");
    std::vector<ParticleRegion> out;
    for (const auto& name : regions.keys())
    {
        const io::Dictionary& r = regions.subDict(name);
        ParticleRegion region{name, r.get<word>("type"), {}, {}};
        for (int k = 0; k < 3; ++k)
        {
            const std::vector<label> range = r.get<std::vector<label>>(typeWords[k]);
            if (range.size() != 2)
                r.fatal(std::string(typeWords[k]) + " must be (first count)", r.entry(typeWords[k]).line);
            region.ids.first[k] = range[0];
            region.ids.count[k] = range[1];
        }
        out.push_back(region);
    }
    return out;
}

} // namespace mps::generation
