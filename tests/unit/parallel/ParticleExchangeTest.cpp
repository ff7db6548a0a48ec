// The particle exchange between two ranks (run under mpirun -np 2, tests/unit/parallel/
// runMPI.sh): a hand-built decomposition of a lattice, particles moved across the cut by
// hand; after migration every particle is on exactly one rank, the one whose box holds it,
// with all its fields; the halo is exactly the other rank's particles within the radius of this
// rank's box, and updateHalo refreshes them from their owners. In 2-D (n (2 1 1)) and 3-D
// (n (1 1 2)).

#include "parallel/ParticleExchange.hpp"
#include "parallel/SimpleDecomposition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

using namespace mps;
using parallel::Communicator;
using parallel::ParticleExchange;
using parallel::SimpleDecomposition;

namespace {

constexpr scalar L0 = 0.01, re = 2.1 * L0;

/// Every rank's communicator (MPI started by main).
const Communicator& world()
{
    static const Communicator comm = Communicator::world();
    return comm;
}

/// A lattice: nx x ny (x nz) fluid particles and a row of wall particles below, ids in order.
ParticleSet lattice(int nx, int ny, int nz)
{
    ParticleSet p;
    label id = 0;
    for (int k = 0; k < nz; ++k)
    {
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                p.add(Vector(i, j, k) * L0, ParticleType::fluid, id++);
        for (int i = 0; i < nx; ++i)
            p.add(Vector(i, -1, k) * L0, ParticleType::wall, id++);
    }
    return p;
}

/// The fields a particle carries, from its id (so any rank can tell what it should hold).
void setFields(ParticleSet& p, std::size_t i)
{
    const label id = p.id[i];
    p.velocity[i] = Vector(1e-3 * id, -2e-3 * id, 0.5);
    p.pressure[i] = 10.0 * id;
    p.numberDensity[i] = id + 0.25;
    p.freeSurface[i] = static_cast<std::uint8_t>(id % 2);
}

void expectFields(const ParticleSet& p, std::size_t i)
{
    const label id = p.id[i];
    EXPECT_EQ(p.velocity[i], Vector(1e-3 * id, -2e-3 * id, 0.5)) << "id " << id;
    EXPECT_EQ(p.pressure[i], 10.0 * id) << "id " << id;
    EXPECT_EQ(p.numberDensity[i], id + 0.25) << "id " << id;
    EXPECT_EQ(p.freeSurface[i], id % 2) << "id " << id;
}

/// This rank's part of the global lattice under d.
ParticleSet owned(const ParticleSet& global, const SimpleDecomposition& d, int rank)
{
    ParticleSet p;
    for (std::size_t i = 0; i < global.size(); ++i)
        if (d.owner(global.position[i]) == rank)
        {
            p.add(global.position[i], global.type[i], global.id[i]);
            setFields(p, p.size() - 1);
        }
    return p;
}

/// Every rank's (id, position, type), gathered on every rank.
struct Everyone
{
    labelField id;
    vectorField position;
    std::vector<ParticleType> type;
    std::vector<int> rank;
};

Everyone gatherEveryone(const ParticleSet& p, std::size_t count)
{
    labelField id(p.id.begin(), p.id.begin() + static_cast<long>(count));
    std::vector<double> xyz;
    std::vector<std::int8_t> type;
    std::vector<int> rank(count, world().rank());
    for (std::size_t i = 0; i < count; ++i)
    {
        for (int a = 0; a < 3; ++a)
            xyz.push_back(p.position[i][a]);
        type.push_back(static_cast<std::int8_t>(p.type[i]));
    }
    Everyone all;
    all.id = world().allGather(id);
    const auto allXyz = world().allGather(xyz);
    for (std::size_t k = 0; k < all.id.size(); ++k)
        all.position.emplace_back(allXyz[3 * k], allXyz[3 * k + 1], allXyz[3 * k + 2]);
    for (const auto t : world().allGather(type))
        all.type.push_back(static_cast<ParticleType>(t));
    all.rank = world().allGather(rank);
    return all;
}

struct Layout
{
    int dimension;
    std::array<int, 3> n;
    int nx, ny, nz;
    int axis; ///< the cut axis
};

class ParticleExchangeTwoRanks : public ::testing::TestWithParam<Layout>
{
protected:
    void SetUp() override
    {
        if (world().size() != 2) GTEST_SKIP() << "needs mpirun -np 2";
    }
};

} // namespace

TEST_P(ParticleExchangeTwoRanks, crossingParticleIsNeitherLostNorDuplicated)
{
    const Layout layout = GetParam();
    const int axis = layout.axis;
    const ParticleSet global = lattice(layout.nx, layout.ny, layout.nz);
    const SimpleDecomposition d(layout.n, global.position);
    ASSERT_EQ(d.cuts(axis).size(), 1u);
    const scalar cut = d.cuts(axis)[0];
    const int rank = world().rank();
    ParticleSet p = owned(global, d, rank);
    ParticleExchange exchange(d, world(), re);

    // by hand: rank 0's fluid particle nearest the cut moves 1.5 L0 across it, rank 1's
    // nearest moves the other way; a third moves within its box; an inactive one is put across
    // the cut and must stay where it is
    auto nearestToCut = [&](ParticleType t, std::size_t skip)
    {
        std::size_t best = p.size();
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.type[i] == t && i != skip &&
                (best == p.size() ||
                 std::abs(p.position[i][axis] - cut) < std::abs(p.position[best][axis] - cut)))
                best = i;
        return best;
    };
    const std::size_t crossing = nearestToCut(ParticleType::fluid, p.size());
    const label crossingId = p.id[crossing];
    const scalar towards = rank == 0 ? 1 : -1;
    p.position[crossing][axis] = cut + towards * 0.5 * L0;
    const Vector arrival = p.position[crossing];
    const std::size_t staying = nearestToCut(ParticleType::fluid, crossing);
    p.position[staying][axis] -= towards * 0.3 * L0;
    const std::size_t asleep = nearestToCut(ParticleType::wall, p.size());
    p.type[asleep] = ParticleType::inactive;
    p.position[asleep][axis] = cut + towards * 3 * L0;
    const label asleepId = p.id[asleep];

    const label sent = exchange.migrate(p);
    EXPECT_EQ(sent, 1);
    EXPECT_EQ(exchange.owned(), p.size());
    EXPECT_EQ(exchange.ghosts(), 0u);

    // every id once, over both ranks; the total unchanged
    labelField ids = world().allGather(p.id);
    std::sort(ids.begin(), ids.end());
    ASSERT_EQ(ids.size(), global.size());
    for (std::size_t k = 0; k < ids.size(); ++k)
        ASSERT_EQ(ids[k], static_cast<label>(k));
    EXPECT_EQ(world().sum(static_cast<label>(p.size())), static_cast<label>(global.size()));

    // each particle where its box is, with all its fields; the other rank's crossing particle
    // arrived here
    const label arrivingId = world().allGather(labelField{crossingId})[1 - rank];
    bool arrived = false, asleepHere = false;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] != ParticleType::inactive)
        {
            EXPECT_EQ(d.owner(p.position[i]), rank) << "id " << p.id[i];
        }
        expectFields(p, i);
        arrived |= p.id[i] == arrivingId;
        asleepHere |= p.id[i] == asleepId;
        if (p.id[i] == crossingId) ADD_FAILURE() << "id " << crossingId << " is still here";
    }
    EXPECT_TRUE(arrived);
    EXPECT_TRUE(asleepHere);
    // the one that arrived here is at the position the other rank moved it to
    const auto arrivals =
        world().allGather(std::vector<double>{arrival.x(), arrival.y(), arrival.z()});
    const Vector expected(arrivals[3 * (1 - rank)], arrivals[3 * (1 - rank) + 1],
                          arrivals[3 * (1 - rank) + 2]);
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.id[i] == arrivingId)
        {
            EXPECT_EQ(p.position[i], expected);
        }

    // a second migration has nothing to move
    EXPECT_EQ(world().sum(exchange.migrate(p)), 0);
}

TEST_P(ParticleExchangeTwoRanks, haloIsExactlyTheOtherRanksParticlesWithinTheRadius)
{
    const Layout layout = GetParam();
    const ParticleSet global = lattice(layout.nx, layout.ny, layout.nz);
    const SimpleDecomposition d(layout.n, global.position);
    const int rank = world().rank();
    ParticleSet p = owned(global, d, rank);
    // shake the positions (by id) so that distances to the cut are not all lattice multiples
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.isFluid(i))
            p.position[i] += 0.3 * L0 * Vector(std::sin(1.0 * p.id[i]), std::cos(2.0 * p.id[i]), 0);
    ParticleExchange exchange(d, world(), re);
    exchange.migrate(p);
    const std::size_t ownedCount = p.size();
    const Everyone all = gatherEveryone(p, ownedCount);

    exchange.buildHalo(p);
    ASSERT_EQ(exchange.owned(), ownedCount);
    ASSERT_EQ(p.size(), ownedCount + exchange.ghosts());

    // brute force over every particle of both ranks: two boxes share the one cut plane, so
    // "within re of this box" is "the other rank's and within re of the cut"
    const scalar cut = d.cuts(layout.axis)[0];
    std::set<label> expected, got;
    for (std::size_t k = 0; k < all.id.size(); ++k)
        if (all.rank[k] != rank && all.type[k] != ParticleType::inactive &&
            std::abs(all.position[k][layout.axis] - cut) <= re)
            expected.insert(all.id[k]);
    for (std::size_t i = ownedCount; i < p.size(); ++i)
    {
        EXPECT_TRUE(got.insert(p.id[i]).second) << "ghost id " << p.id[i] << " twice";
        expectFields(p, i);
    }
    EXPECT_EQ(got, expected);
    EXPECT_GT(expected.size(), 0u);
    // no ghost is a particle owned here
    for (std::size_t i = 0; i < ownedCount; ++i)
        EXPECT_EQ(got.count(p.id[i]), 0u);
    // the ghosts hold the owner's positions
    std::map<label, Vector> position;
    for (std::size_t k = 0; k < all.id.size(); ++k)
        position[all.id[k]] = all.position[k];
    for (std::size_t i = ownedCount; i < p.size(); ++i)
        EXPECT_EQ(p.position[i], position[p.id[i]]);

    // the owners compute new values; updateHalo brings them to the ghosts
    for (std::size_t i = 0; i < ownedCount; ++i)
    {
        p.pressure[i] = 7.0 * p.id[i] + 1;
        p.position[i] += Vector(0, L0, 0);
        p.freeSurface[i] = static_cast<std::uint8_t>(1 - p.id[i] % 2);
    }
    exchange.updateHalo(p.pressure);
    exchange.updateHalo(p.position);
    exchange.updateHalo(p.freeSurface);
    for (std::size_t i = ownedCount; i < p.size(); ++i)
    {
        EXPECT_EQ(p.pressure[i], 7.0 * p.id[i] + 1);
        EXPECT_EQ(p.position[i], position[p.id[i]] + Vector(0, L0, 0));
        EXPECT_EQ(p.freeSurface[i], 1 - p.id[i] % 2);
    }

    exchange.removeHalo(p);
    EXPECT_EQ(p.size(), ownedCount);
    EXPECT_EQ(exchange.ghosts(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Layouts, ParticleExchangeTwoRanks,
                         ::testing::Values(Layout{2, {2, 1, 1}, 30, 10, 1, 0},
                                           Layout{3, {1, 1, 2}, 6, 6, 8, 2}),
                         [](const auto& info) { return info.param.dimension == 2 ? "2D" : "3D"; });

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    world(); // MPI_Init before any test; finalised at exit by MPIEnvironment
    const int failed = RUN_ALL_TESTS();
    // every rank's verdict decides the exit status of both; 77 (ctest: skipped) where the
    // tests were skipped (not on two ranks) and none failed
    if (world().max(static_cast<label>(failed)) != 0) return 1;
    const int skipped = ::testing::UnitTest::GetInstance()->skipped_test_count();
    return world().max(static_cast<label>(skipped)) != 0 ? 77 : 0;
}
