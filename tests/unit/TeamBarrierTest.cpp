// TeamBarrier: no thread passes until the whole team has arrived, over many
// reuses, with and without the spin (ISPH_BARRIER_SPIN_US is read once, so
// the sleep path is exercised by a team larger than the cores).
#include "core/TeamBarrier.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <vector>

using namespace isph;

TEST(TeamBarrier, NoThreadPassesBeforeTheTeamArrives)
{
    for (const int team : {1, 2, 3, 6})
    {
        TeamBarrier barrier(team);
        std::atomic<int> arrived{0};
        std::atomic<int> early{0};
        constexpr int rounds = 2000;
#pragma omp parallel num_threads(team)
        {
            if (omp_get_num_threads() == team)
            {
                for (int round = 0; round < rounds; ++round)
                {
                    arrived.fetch_add(1);
                    barrier.wait();
                    // Every thread of this round has arrived.
                    if (arrived.load() < (round + 1) * team)
                        early.fetch_add(1);
                    barrier.wait();
                }
            }
        }
        EXPECT_EQ(early.load(), 0) << team << " threads";
        EXPECT_EQ(arrived.load(), rounds * team) << team << " threads";
    }
}

TEST(TeamBarrier, PublishesWhatWasWrittenBeforeIt)
{
    constexpr int team = 2;
    TeamBarrier barrier(team);
    std::vector<int> slots(team, 0);
    int wrong = 0;
#pragma omp parallel num_threads(team) reduction(+ : wrong)
    {
        const int me = omp_get_thread_num();
        if (omp_get_num_threads() == team)
        {
            for (int round = 1; round <= 5000; ++round)
            {
                slots[static_cast<std::size_t>(me)] = round;
                barrier.wait();
                if (slots[static_cast<std::size_t>(1 - me)] != round)
                    ++wrong;
                barrier.wait();
            }
        }
    }
    EXPECT_EQ(wrong, 0);
}
