#include "generation/ParticleGenerator.hpp"

#include "generation/Region.hpp"

#include "core/Error.hpp"
#include "core/Vertical.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <tuple>

namespace mps::generation {

ParticleGenerator::ParticleGenerator(scalar L0, int dimension) : L0_(L0), dimension_(dimension) {}

std::array<long, 3> ParticleGenerator::cellCount(const Vector& min, const Vector& max) const
{
    std::array<long, 3> n{1, 1, 1};
    for (int d = 0; d < dimension_; ++d) n[d] = std::lround((max[d] - min[d]) / L0_);
    return n;
}

Vector ParticleGenerator::site(const Vector& min, long i, long j, long k) const
{
    Vector r(min.x() + (i + 0.5) * L0_, min.y() + (j + 0.5) * L0_,
             dimension_ == 3 ? min.z() + (k + 0.5) * L0_ : 0.0);
    return r;
}

void ParticleGenerator::addFluidBox(const word& name, const Vector& min, const Vector& max,
                                    const Vector& velocity, bool hydrostatic, scalar rho, scalar g)
{
    RegionCount count{name, "fluidBox"};
    const auto n = cellCount(min, max);
    const int up = verticalAxis(dimension_);
    for (long k = 0; k < n[2]; ++k)
        for (long j = 0; j < n[1]; ++j)
            for (long i = 0; i < n[0]; ++i)
            {
                const Vector r = site(min, i, j, k);
                candidates_.add(r, ParticleType::fluid, 0);
                candidates_.velocity.back() = velocity;
                if (hydrostatic) candidates_.pressure.back() = rho * g * (max[up] - r[up]);
                ++count.fluid;
            }
    counts_.push_back(count);
}

void ParticleGenerator::addTank(const word& name, const Vector& min, const Vector& max,
                                bool openTop, int wallLayers, int dummyLayers)
{
    RegionCount count{name, "tank"};
    const auto n = cellCount(min, max);
    const long layers = wallLayers + dummyLayers;
    std::array<long, 3> lo{-layers, -layers, 0}, hi{n[0] + layers, n[1] + layers, 1};
    if (dimension_ == 3)
    {
        lo[2] = -layers;
        hi[2] = n[2] + layers;
    }
    if (openTop) hi[verticalAxis(dimension_)] = n[verticalAxis(dimension_)];
    for (long k = lo[2]; k < hi[2]; ++k)
        for (long j = lo[1]; j < hi[1]; ++j)
            for (long i = lo[0]; i < hi[0]; ++i)
            {
                // layer = how many sites outside the interior (Chebyshev distance)
                long layer = 0;
                const std::array<long, 3> idx{i, j, k};
                for (int d = 0; d < dimension_; ++d)
                    layer = std::max({layer, -idx[d], idx[d] - n[d] + 1});
                if (layer == 0) continue;
                const bool wall = layer <= wallLayers;
                candidates_.add(site(min, i, j, k), wall ? ParticleType::wall : ParticleType::dummy, 0);
                ++(wall ? count.wall : count.dummy);
            }
    counts_.push_back(count);
}

void ParticleGenerator::addSolidBox(const word& name, const Vector& min, const Vector& max,
                                    int wallLayers)
{
    RegionCount count{name, "solidBox"};
    const auto n = cellCount(min, max);
    for (long k = 0; k < n[2]; ++k)
        for (long j = 0; j < n[1]; ++j)
            for (long i = 0; i < n[0]; ++i)
            {
                long depth = std::numeric_limits<long>::max();
                const std::array<long, 3> idx{i, j, k};
                for (int d = 0; d < dimension_; ++d)
                    depth = std::min({depth, idx[d] + 1, n[d] - idx[d]});
                const bool wall = depth <= wallLayers;
                candidates_.add(site(min, i, j, k), wall ? ParticleType::wall : ParticleType::dummy, 0);
                ++(wall ? count.wall : count.dummy);
            }
    counts_.push_back(count);
}

ParticleSet ParticleGenerator::build()
{
    // lattice sites keyed by rounded position / L0; boundary particles first
    using Key = std::tuple<long, long, long>;
    auto key = [&](const Vector& r) {
        return Key{std::lround(std::floor(r.x() / L0_)), std::lround(std::floor(r.y() / L0_)),
                   std::lround(std::floor(r.z() / L0_))};
    };
    std::map<Key, std::size_t> boundary;
    ParticleSet out;
    removedFluid_ = removedBoundary_ = 0;
    const std::size_t n = candidates_.size();
    for (ParticleType type : {ParticleType::wall, ParticleType::dummy})
        for (std::size_t i = 0; i < n; ++i)
        {
            if (candidates_.type[i] != type) continue;
            if (!boundary.emplace(key(candidates_.position[i]), i).second)
            {
                ++removedBoundary_;
                continue;
            }
            out.add(candidates_.position[i], type, 0);
        }
    // a fluid particle is removed if any boundary particle is closer than L0/2
    for (std::size_t i = 0; i < n; ++i)
    {
        if (candidates_.type[i] != ParticleType::fluid) continue;
        const Vector& r = candidates_.position[i];
        const auto [cx, cy, cz] = key(r);
        bool overlaps = false;
        for (long dz = -1; dz <= 1 && !overlaps; ++dz)
            for (long dy = -1; dy <= 1 && !overlaps; ++dy)
                for (long dx = -1; dx <= 1 && !overlaps; ++dx)
                {
                    const auto it = boundary.find(Key{cx + dx, cy + dy, cz + dz});
                    if (it != boundary.end() &&
                        (candidates_.position[it->second] - r).norm() < 0.5 * L0_)
                        overlaps = true;
                }
        if (overlaps)
        {
            ++removedFluid_;
            continue;
        }
        out.add(r, ParticleType::fluid, 0);
        out.velocity.back() = candidates_.velocity[i];
        out.pressure.back() = candidates_.pressure[i];
    }
    for (std::size_t i = 0; i < out.size(); ++i) out.id[i] = static_cast<label>(i);
    return out;
}

ParticleSet generateParticles(const io::Dictionary& dict, scalar L0, int dimension, scalar rho,
                              const Vector& g, std::ostream& log)
{
    // other top-level entries are free: they hold $macro values used in the regions
    const io::Dictionary& regions = dict.subDict("regions");
    if (regions.keys().empty())
        regions.fatal("no regions in dictionary \"" + regions.name() + "\"", regions.line());
    const RegionSetup setup{L0, dimension, rho, g.norm()};
    std::vector<std::unique_ptr<Region>> selected;
    for (const auto& name : regions.keys())
        selected.push_back(regionTypes().select(regions.subDict(name), "type", name, setup));
    ParticleGenerator generator(L0, dimension);
    for (const auto& region : selected) region->addTo(generator);
    // fluid must start inside a container (when there is one): outside it would fall forever
    const scalar tolerance = 1e-9 * L0;
    const auto first = std::find_if(selected.begin(), selected.end(),
                                    [](const auto& region) { return region->container(); });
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
            region->dict().fatal("fluid particles of region " + region->name() +
                                     " lie outside tank " + (*first)->name() +
                                     ": the region must lie inside a tank's min .. max",
                                 region->dict().entry("max").line);
    }
    ParticleSet particles = generator.build();
    for (const auto& c : generator.counts())
        log << "    region " << c.name << " (" << c.type << "): " << c.fluid << " fluid, "
            << c.wall << " wall, " << c.dummy << " dummy\n";
    log << "Removed " << generator.removedFluid() << " fluid particle(s) overlapping walls and "
        << generator.removedBoundary() << " duplicate boundary particle(s)\n";
    if (particles.count(ParticleType::fluid) == 0)
        regions.fatal("the regions make no fluid particle (is every fluidBox inside a solid?)",
                      regions.line());
    return particles;
}

} // namespace mps::generation
