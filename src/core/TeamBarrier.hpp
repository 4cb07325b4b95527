#pragma once
// A barrier for the threads of one OpenMP team that spins briefly before it
// sleeps.  OpenMP's own barrier under OMP_WAIT_POLICY=passive (every
// program's default, src/case/Application.cpp) puts a waiting thread to
// sleep at once, and on these virtual machines waking it costs tens of
// microseconds (a futex and an interprocessor interrupt; 13 % of a 2-thread
// step's samples at 20 000 particles with AMG were the kernel's).  The
// pressure solve passes a barrier about ten times an iteration, so it
// spins first, for a bounded time (default 5 us, ISPH_BARRIER_SPIN_US), then
// sleeps on a futex: on a machine whose cores are busy with other work a
// waiting thread takes at most that long from them.
#include <atomic>

namespace isph
{

class TeamBarrier
{
public:
    explicit TeamBarrier(int team);

    int team() const { return team_; }

    // Returns when all `team` threads have called it.
    void wait();

    // The longest spin before sleeping, in microseconds (ISPH_BARRIER_SPIN_US,
    // else 20).
    static double spinMicroseconds();

private:
    int team_;
    int maxSpinNanoseconds_;
    alignas(64) std::atomic<int> spinNanoseconds_;
    alignas(64) std::atomic<int> arrived_{0};
    alignas(64) std::atomic<int> generation_{0};
    alignas(64) std::atomic<int> sleepers_{0};
};

} // namespace isph
