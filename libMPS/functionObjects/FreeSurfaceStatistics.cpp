#include "functionObjects/FreeSurfaceStatistics.hpp"

#include "core/Vertical.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <limits>
#include <unordered_map>
#include <utility>

namespace mps::functionObjects {

namespace {
const bool added = functionObjects().add<FreeSurfaceStatistics>("freeSurfaceStatistics");

/// The highest fluid particle of each column of width L0 (2-D: along x; 3-D: an L0 x L0
/// column in x and y), and the local surface height from them.
class ColumnTops
{
public:
    /// The columns of the fluid particles of particles.
    ColumnTops(const ParticleSet& particles, scalar L0, int dimension)
        : L0_(L0), dimension_(dimension)
    {
        const int up = verticalAxis(dimension);
        for (std::size_t i = 0; i < particles.size(); ++i)
            if (particles.isFluid(i))
                raise(column(particles.position[i]), particles.position[i][up]);
    }

    /// Each column's top over the particles of every rank of comm: the largest of the ranks'
    /// tops (every rank's columns gathered to every rank).
    void maxOverRanks(const parallel::Communicator& comm)
    {
        if (comm.size() == 1) return;
        std::vector<Entry> mine;
        mine.reserve(top_.size());
        for (const auto& [key, height] : top_) mine.push_back({key.first, key.second, height});
        for (const Entry& e : comm.allGather(mine)) raise({e.cx, e.cy}, e.top);
    }

    /// The local surface height at r: the highest top of r's column and its neighbours
    /// (within one L0 horizontally); the lowest scalar if none holds fluid.
    scalar surfaceHeight(const Vector& r) const
    {
        scalar h = std::numeric_limits<scalar>::lowest();
        const auto [cx, cy] = column(r);
        const std::int64_t reach = dimension_ == 3 ? 1 : 0;
        for (std::int64_t c = cx - 1; c <= cx + 1; ++c)
            for (std::int64_t d = cy - reach; d <= cy + reach; ++d)
                if (const auto it = top_.find(Key{c, d}); it != top_.end())
                    h = std::max(h, it->second);
        return h;
    }

private:
    /// The two horizontal column indices (the second 0 in 2-D).
    using Key = std::pair<std::int64_t, std::int64_t>;
    struct KeyHash
    {
        std::size_t operator()(const Key& k) const
        {
            return std::hash<std::int64_t>()(k.first) ^ (std::hash<std::int64_t>()(k.second) << 1);
        }
    };
    /// A column and its top, as sent between ranks.
    struct Entry
    {
        std::int64_t cx, cy;
        scalar top;
    };

    Key column(const Vector& r) const
    {
        return Key{static_cast<std::int64_t>(std::floor(r.x() / L0_)),
                   dimension_ == 3 ? static_cast<std::int64_t>(std::floor(r.y() / L0_)) : 0};
    }
    void raise(const Key& key, scalar height)
    {
        auto [it, inserted] = top_.emplace(key, height);
        if (!inserted) it->second = std::max(it->second, height);
    }

    scalar L0_;
    int dimension_;
    std::unordered_map<Key, scalar, KeyHash> top_;
};

} // namespace

FreeSurfaceStatistics::FreeSurfaceStatistics(const io::Dictionary& dict, const word& name,
                                             const RunInfo& run)
    : FunctionObject(dict, name, run)
{
    dict.checkKeywords({"type", "writeControl", "writeInterval", "depth"});
    depth_ = dict.getOrDefault<scalar>("depth", 3) * run.kernel.L0();
    if (!writesOutput()) return;
    file_.open(outputDirectory() / "freeSurfaceStatistics.dat");
    file_ << "# depth " << depth_ << " m\n# Time fluid surface misflagged\n";
}

void FreeSurfaceStatistics::write(const ParticleSet& particles)
{
    const int up = verticalAxis(run_.kernel.dimension());
    // max per column: the surface height at a particle is the top of the columns around it,
    // which may hold other ranks' particles (a cut across or along a column)
    ColumnTops top(particles, run_.kernel.L0(), run_.kernel.dimension());
    top.maxOverRanks(run_.comm);
    label fluid = 0, surface = 0, misflagged = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!particles.isFluid(i)) continue;
        ++fluid;
        if (!particles.freeSurface[i]) continue;
        ++surface;
        if (particles.position[i][up] < top.surfaceHeight(particles.position[i]) - depth_)
            ++misflagged;
    }
    // sum: each particle is counted by the one rank that owns it
    const std::vector<label> counts = run_.comm.sum(std::vector<label>{fluid, surface, misflagged});
    if (!writesOutput()) return;
    file_ << std::setprecision(10) << run_.time.value() << ' ' << counts[0] << ' ' << counts[1]
          << ' ' << counts[2] << std::endl;
}

} // namespace mps::functionObjects
