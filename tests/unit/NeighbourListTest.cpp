// NeighbourList (neighbourhood/NeighbourList.hpp) against a brute-force
// search: a random cloud of fluid, wall and dummy particles, built with 1, 2
// and 3 threads.  Each row must hold exactly the particles within the radius,
// in ascending index, whatever thread wrote it (the rows are written chunk by
// chunk into per-thread buffers, then copied to their places); a dummy
// particle and a solid particle with no fluid within a cell get no row; and
// keepWithin at moved positions must keep exactly the listed pairs within the
// smaller radius, in the list's order.
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <memory>
#include <random>
#include <vector>

using namespace isph;

namespace
{
// 3000 particles in a box 1 x 0.6 (x 0.3): fluid in the left part, a wall
// band along the bottom and the right, dummies behind it; a few far solid
// particles no fluid reaches.
ParticleSet cloud()
{
    std::mt19937 random(12345);
    std::uniform_real_distribution<scalar> u(0, 1);
    ParticleSet p;
    label id = 0;
    for (int k = 0; k < 3000; ++k)
    {
        Vector r = Vector::Zero();
        r[0] = u(random);
        r[1] = 0.6 * u(random);
        if (dim == 3)
            r[dim - 1] = 0.3 * u(random);
        ParticleType type = ParticleType::fluid;
        if (r[1] < 0.05 || r[0] > 0.9)
            type = r[1] < 0.02 || r[0] > 0.95 ? ParticleType::dummy : ParticleType::wall;
        p.add(r, type, id++, Vector::Zero(), 0, 1000);
    }
    for (int k = 0; k < 5; ++k)
    {
        Vector r = Vector::Constant(3.0 + k);
        p.add(r, ParticleType::wall, id++, Vector::Zero(), 0, 1000);
    }
    return p;
}

// The neighbours of each row, by brute force over every pair (the test's
// O(N^2) is the reference, not the method).
std::vector<std::vector<std::int32_t>> bruteForce(const ParticleSet& p, scalar radius,
                                                  const std::vector<bool>& hasRow)
{
    std::vector<std::vector<std::int32_t>> rows(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!hasRow[i])
            continue;
        for (std::size_t j = 0; j < p.size(); ++j)
            if (j != i && (p.position[i] - p.position[j]).squaredNorm() < radius * radius)
                rows[i].push_back(static_cast<std::int32_t>(j));
    }
    return rows;
}

std::vector<std::int32_t> row(const NeighbourList& nl, std::size_t i)
{
    return {nl.begin(i), nl.end(i)};
}
} // namespace

TEST(NeighbourList, RowsAreTheBruteForceNeighboursInIndexOrderWithAnyThreadCount)
{
    const scalar radius = 0.06;
    std::vector<std::vector<std::int32_t>> first;
    for (int threads : {1, 2, 3})
    {
        omp_set_num_threads(threads);
        ParticleSet p = cloud();
        NeighbourList nl;
        nl.build(p, radius);
        ASSERT_EQ(nl.size(), p.size());
        // Which particles get a row: fluid, and solid with fluid in the
        // adjacent cells (of side >= radius, so any solid within radius of
        // fluid has one); never a dummy.
        std::vector<bool> hasRow(p.size());
        std::size_t solidRows = 0, dryFar = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            hasRow[i] = nl.count(i) > 0 || isFluid(p.type[i]);
            if (p.type[i] == static_cast<std::uint8_t>(ParticleType::dummy))
                EXPECT_EQ(nl.count(i), 0u) << "a dummy particle got a row";
            if (p.type[i] == static_cast<std::uint8_t>(ParticleType::wall) && nl.count(i) > 0)
                ++solidRows;
            if (p.position[i][0] > 2)
            {
                EXPECT_EQ(nl.count(i), 0u) << "a solid particle no fluid reaches got a row";
                ++dryFar;
            }
        }
        EXPECT_GT(solidRows, 50u);
        EXPECT_EQ(dryFar, 5u);
        const auto expected = bruteForce(p, radius, hasRow);
        std::size_t pairs = 0;
        std::vector<std::vector<std::int32_t>> rows(p.size());
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            rows[i] = row(nl, i);
            if (p.type[i] != static_cast<std::uint8_t>(ParticleType::wall))
                EXPECT_EQ(rows[i], expected[i]) << "row " << i << ", " << threads << " threads";
            else if (!rows[i].empty())
                EXPECT_EQ(rows[i], expected[i])
                    << "wall row " << i << ", " << threads << " threads";
            pairs += rows[i].size();
        }
        EXPECT_EQ(pairs, nl.pairCount());
        EXPECT_GT(pairs, 10 * p.size() / (dim == 2 ? 1 : 4));
        // A copy reads its own rows: the same, and still after the original is gone.
        auto copy = std::make_unique<NeighbourList>(nl);
        NeighbourList assigned;
        assigned = *copy;
        copy.reset();
        for (std::size_t i = 0; i < p.size(); ++i)
            ASSERT_EQ(row(assigned, i), rows[i]) << "copied row " << i;
        if (first.empty())
            first = rows;
        else
            EXPECT_EQ(rows, first) << threads << " threads built other rows than one";

        // keepWithin: the pairs of the list closer than 0.05 at moved positions.
        std::mt19937 random(7);
        std::uniform_real_distribution<scalar> u(-0.004, 0.004);
        std::vector<Vector> moved = p.position;
        for (Vector& r : moved)
            for (int d = 0; d < dim; ++d)
                r[d] += u(random);
        NeighbourList support;
        support.keepWithin(nl, moved, 0.05);
        ASSERT_EQ(support.size(), nl.size());
        std::size_t kept = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            std::vector<std::int32_t> want;
            for (std::int32_t j : rows[i])
                if ((moved[i] - moved[static_cast<std::size_t>(j)]).squaredNorm() < 0.05 * 0.05)
                    want.push_back(j);
            EXPECT_EQ(row(support, i), want)
                << "support row " << i << ", " << threads << " threads";
            kept += want.size();
        }
        EXPECT_GT(kept, 0u);
        EXPECT_LT(kept, pairs);
    }
    omp_set_num_threads(1);
}
