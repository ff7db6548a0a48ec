#include "generation/ParticleGenerator.hpp"

#include "generation/Region.hpp"

#include "core/Error.hpp"
#include "core/Vertical.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <unordered_map>

namespace mps::generation {

namespace {
struct SiteHash
{
    std::size_t operator()(const SiteIndex& m) const
    {
        std::size_t h = static_cast<std::size_t>(m[0]) * 73856093u;
        h ^= static_cast<std::size_t>(m[1]) * 19349663u;
        h ^= static_cast<std::size_t>(m[2]) * 83492791u;
        return h;
    }
};
} // namespace

ParticleGenerator::ParticleGenerator(const Lattice& lattice) : lattice_(lattice) {}

ParticleGenerator::ParticleGenerator(scalar L0, int dimension)
    : lattice_{Vector::Zero(), L0, dimension}
{
}

void ParticleGenerator::beginRegion(RegionCount region)
{
    regions_.push_back(std::move(region));
}

void ParticleGenerator::add(const SiteIndex& m, ParticleType type, const Vector& velocity,
                            scalar pressure)
{
    RegionCount& region = regions_.back();
    candidates_.push_back({m, type, regions_.size() - 1, velocity, pressure});
    ++(type == ParticleType::fluid  ? region.fluid
       : type == ParticleType::wall ? region.wall
                                    : region.dummy);
}

SiteIndex ParticleGenerator::firstSite(const Vector& min) const
{
    SiteIndex m{0, 0, 0};
    for (int d = 0; d < lattice_.dimension; ++d) m[d] = lattice_.nearestLine(min[d], d);
    return m;
}

std::array<long, 3> ParticleGenerator::cellCount(const Vector& min, const Vector& max) const
{
    std::array<long, 3> n{1, 1, 1};
    for (int d = 0; d < lattice_.dimension; ++d) n[d] = std::lround((max[d] - min[d]) / lattice_.L0);
    return n;
}

void ParticleGenerator::addFluidBox(const word& name, const Vector& min, const Vector& max,
                                    const Vector& velocity, bool hydrostatic, scalar rho, scalar g)
{
    beginRegion({.name = name, .type = "fluidBox", .fillsAroundSolids = true});
    const auto n = cellCount(min, max);
    const SiteIndex first = firstSite(min);
    const int up = verticalAxis(lattice_.dimension);
    for (long k = 0; k < n[2]; ++k)
        for (long j = 0; j < n[1]; ++j)
            for (long i = 0; i < n[0]; ++i)
            {
                const SiteIndex m{first[0] + i, first[1] + j, first[2] + k};
                const scalar height = max[up] - lattice_.site(m)[up];
                add(m, ParticleType::fluid, velocity, hydrostatic ? rho * g * height : 0.0);
            }
}

void ParticleGenerator::addTank(const word& name, const Vector& min, const Vector& max,
                                bool openTop, int wallLayers, int dummyLayers)
{
    beginRegion({.name = name, .type = "tank"});
    const auto n = cellCount(min, max);
    const SiteIndex first = firstSite(min);
    const int dimension = lattice_.dimension;
    const long layers = wallLayers + dummyLayers;
    std::array<long, 3> lo{-layers, -layers, 0}, hi{n[0] + layers, n[1] + layers, 1};
    if (dimension == 3)
    {
        lo[2] = -layers;
        hi[2] = n[2] + layers;
    }
    if (openTop) hi[verticalAxis(dimension)] = n[verticalAxis(dimension)];
    for (long k = lo[2]; k < hi[2]; ++k)
        for (long j = lo[1]; j < hi[1]; ++j)
            for (long i = lo[0]; i < hi[0]; ++i)
            {
                // layer = how many sites outside the interior (Chebyshev distance)
                long layer = 0;
                const std::array<long, 3> idx{i, j, k};
                for (int d = 0; d < dimension; ++d)
                    layer = std::max({layer, -idx[d], idx[d] - n[d] + 1});
                if (layer == 0) continue;
                add({first[0] + i, first[1] + j, first[2] + k},
                    layer <= wallLayers ? ParticleType::wall : ParticleType::dummy);
            }
}

void ParticleGenerator::addSolidBox(const word& name, const Vector& min, const Vector& max,
                                    int wallLayers)
{
    beginRegion({.name = name, .type = "solidBox", .solid = true});
    const auto n = cellCount(min, max);
    const SiteIndex first = firstSite(min);
    for (long k = 0; k < n[2]; ++k)
        for (long j = 0; j < n[1]; ++j)
            for (long i = 0; i < n[0]; ++i)
            {
                long depth = std::numeric_limits<long>::max();
                const std::array<long, 3> idx{i, j, k};
                for (int d = 0; d < lattice_.dimension; ++d)
                    depth = std::min({depth, idx[d] + 1, n[d] - idx[d]});
                add({first[0] + i, first[1] + j, first[2] + k},
                    depth <= wallLayers ? ParticleType::wall : ParticleType::dummy);
            }
}

ParticleSet ParticleGenerator::build()
{
    // boundary particles first, walls before dummies; the first at a site is kept
    std::unordered_map<SiteIndex, std::size_t, SiteHash> boundary, fluid;
    boundary.reserve(candidates_.size());
    ParticleSet out;
    removedFluid_ = removedBoundary_ = 0;
    solidOverlaps_.clear();
    boundaryOverlaps_.clear();
    for (RegionCount& region : regions_) region.kept = {};
    for (ParticleType type : {ParticleType::wall, ParticleType::dummy})
        for (std::size_t i = 0; i < candidates_.size(); ++i)
        {
            const Candidate& c = candidates_[i];
            if (c.type != type) continue;
            const auto [held, added] = boundary.emplace(c.site, i);
            if (!added)
            {
                ++removedBoundary_;
                const std::size_t kept = candidates_[held->second].region;
                if (kept != c.region)
                {
                    auto overlap = std::find_if(
                        boundaryOverlaps_.begin(), boundaryOverlaps_.end(),
                        [&](const BoundaryOverlap& o) {
                            return o.keptRegion == kept && o.lostRegion == c.region;
                        });
                    if (overlap == boundaryOverlaps_.end())
                        overlap = boundaryOverlaps_.insert(boundaryOverlaps_.end(),
                                                           {kept, c.region, 0, lattice_.site(c.site)});
                    ++overlap->count;
                }
                continue;
            }
            regions_[c.region].kept.note(type, static_cast<label>(out.size()));
            out.add(lattice_.site(c.site), type, 0);
        }
    // a fluid particle at a boundary particle's site is removed, as is a second fluid one
    for (std::size_t i = 0; i < candidates_.size(); ++i)
    {
        const Candidate& c = candidates_[i];
        if (c.type != ParticleType::fluid) continue;
        const auto wall = boundary.find(c.site);
        if (wall != boundary.end())
        {
            ++removedFluid_;
            const std::size_t solid = candidates_[wall->second].region;
            if (regions_[solid].solid && !regions_[c.region].fillsAroundSolids)
            {
                auto overlap = std::find_if(solidOverlaps_.begin(), solidOverlaps_.end(),
                                            [&](const SolidOverlap& o) {
                                                return o.fluidRegion == c.region &&
                                                       o.solidRegion == solid;
                                            });
                if (overlap == solidOverlaps_.end())
                    overlap = solidOverlaps_.insert(
                        solidOverlaps_.end(), {c.region, solid, 0, lattice_.site(c.site)});
                ++overlap->count;
            }
            continue;
        }
        if (!fluid.emplace(c.site, i).second)
        {
            ++removedFluid_;
            continue;
        }
        regions_[c.region].kept.note(ParticleType::fluid, static_cast<label>(out.size()));
        out.add(lattice_.site(c.site), ParticleType::fluid, 0);
        out.velocity.back() = c.velocity;
        out.pressure.back() = c.pressure;
    }
    for (std::size_t i = 0; i < out.size(); ++i) out.id[i] = static_cast<label>(i);
    return out;
}

ParticleSet generateParticles(const io::Dictionary& dict, scalar L0, int dimension, scalar rho,
                              const Vector& g, std::ostream& log,
                              const std::filesystem::path& surfaceDirectory,
                              std::vector<ParticleRegion>* made)
{
    // other top-level entries are free: they hold $macro values used in the regions
    const io::Dictionary& regions = dict.subDict("regions");
    if (regions.keys().empty())
        regions.fatal("no regions in dictionary \"" + regions.name() + "\"", regions.line());
    Lattice lattice{dict.getOrDefault<Vector>("latticeOrigin", Vector::Zero()), L0, dimension};
    if (dimension == 2) lattice.origin.z() = 0;
    if (dict.found("latticeOrigin"))
        log << "Lattice origin " << formatPoint(lattice.origin, 3) << ", L0 = " << L0 << " m\n";
    const RegionSetup setup{lattice, rho, g.norm(),
                            std::filesystem::path(dict.file()).parent_path().parent_path(), &log};
    std::vector<std::unique_ptr<Region>> selected;
    for (const auto& name : regions.keys())
        selected.push_back(regionTypes().select(regions.subDict(name), "type", name, setup));
    // a surface in other units than the container's is said before it is drawn
    const auto first = std::find_if(selected.begin(), selected.end(),
                                    [](const auto& region) { return region->container(); });
    if (first != selected.end())
        for (const auto& region : selected) region->checkScale(*(*first)->container());
    ParticleGenerator generator(lattice);
    for (const auto& region : selected) region->addTo(generator);
    // fluid must start inside a container (when there is one): outside it would fall forever
    const scalar tolerance = 1e-9 * L0;
    for (const auto& region : selected)
    {
        const auto fluid = region->fluid();
        if (!fluid || first == selected.end()) continue;
        const bool inside = std::any_of(selected.begin(), selected.end(), [&](const auto& other) {
            const auto box = other->container();
            if (!box) return false;
            for (int d = 0; d < dimension; ++d)
                if (fluid->min[d] < box->min[d] - tolerance || fluid->max[d] > box->max[d] + tolerance)
                    return false;
            return true;
        });
        if (!inside)
        {
            const io::Dictionary& d = region->dict();
            d.fatal("fluid particles of region " + region->name() + " lie outside tank " +
                        (*first)->name() + ": the region must lie inside a tank's min .. max",
                    d.found("max") ? d.entry("max").line : d.entry("type").line);
        }
    }
    ParticleSet particles = generator.build();
    const auto& counts = generator.counts();
    for (std::size_t i = 0; i < counts.size(); ++i)
    {
        const RegionCount& c = counts[i];
        log << "    region " << c.name << " (" << c.type << "): " << c.fluid << " fluid, "
            << c.wall << " wall, " << c.dummy << " dummy\n";
        if (c.fluid + c.wall + c.dummy == 0)
        {
            const io::Dictionary& d = selected[i]->dict();
            d.fatal("region " + c.name + " makes no particle: no lattice site (L0 = " +
                        std::to_string(L0) + " m) lies inside it; is it smaller than L0, or " +
                        "outside the plane z = 0 of a 2-D case?",
                    d.entry("type").line);
        }
    }
    for (const SolidOverlap& o : generator.solidOverlaps())
    {
        const io::Dictionary& d = selected[o.fluidRegion]->dict();
        d.fatal("fluid region " + counts[o.fluidRegion].name + " overlaps solid " +
                    counts[o.solidRegion].name + ": " + std::to_string(o.count) +
                    " of its particles lie in the solid, the first at " +
                    formatPoint(o.first, dimension) + " (to fill around solids, use a fluidBox or " +
                    "a surfaceFluid with a fillLevel)",
                d.entry("type").line);
    }
    if (made)
    {
        const std::size_t base = made->size();
        for (const RegionCount& c : counts) made->push_back({c.name, c.type, c.kept, {}});
        for (const BoundaryOverlap& o : generator.boundaryOverlaps())
            for (const auto& [self, other] : {std::pair{o.keptRegion, o.lostRegion},
                                              std::pair{o.lostRegion, o.keptRegion}})
                (*made)[base + self].sharedSites.push_back({counts[other].name, o.count, o.first});
    }
    log << "Removed " << generator.removedFluid() << " fluid particle(s) overlapping walls and "
        << generator.removedBoundary() << " duplicate boundary particle(s)\n";
    if (particles.count(ParticleType::fluid) == 0)
        regions.fatal("the regions make no fluid particle (is every fluidBox inside a solid?)",
                      regions.line());
    if (!surfaceDirectory.empty())
    {
        // the surfaces of an earlier run (of regions since renamed or removed) go with it
        std::error_code failed;
        std::filesystem::remove_all(surfaceDirectory, failed);
        if (failed)
            throw FatalError("cannot remove the surfaces of an earlier run in \"" +
                             surfaceDirectory.string() + "\": " + failed.message());
        for (const auto& region : selected)
            if (const auto file = region->writeSurface(surfaceDirectory))
                log << "Wrote the surface of region " << region->name() << " as drawn: "
                    << file->string() << "\n";
    }
    return particles;
}

} // namespace mps::generation
