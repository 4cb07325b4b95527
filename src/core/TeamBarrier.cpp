#include "core/TeamBarrier.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <string>
#include <thread>

#if defined(__linux__)
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace isph
{

namespace
{
void relax()
{
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
}

// Sleeps while *word == expected (returns at once if it is not).
void sleepWhile(std::atomic<int>& word, int expected)
{
#if defined(__linux__)
    ::syscall(SYS_futex, reinterpret_cast<int*>(&word), FUTEX_WAIT_PRIVATE, expected, nullptr,
              nullptr, 0);
#else
    if (word.load() == expected)
        std::this_thread::yield();
#endif
}

void wakeAll(std::atomic<int>& word)
{
#if defined(__linux__)
    ::syscall(SYS_futex, reinterpret_cast<int*>(&word), FUTEX_WAKE_PRIVATE, INT_MAX, nullptr,
              nullptr, 0);
#else
    (void)word;
#endif
}
} // namespace

double TeamBarrier::spinMicroseconds()
{
    static const double us = []
    {
        const char* text = std::getenv("ISPH_BARRIER_SPIN_US");
        if (!text || !*text)
            return 20.0;
        char* end = nullptr;
        const double v = std::strtod(text, &end);
        // A value that is not a number in [0, 10 000] is ignored.
        return (end && *end == '\0' && v >= 0 && v <= 1e4) ? v : 20.0;
    }();
    return us;
}

namespace
{
constexpr int probeNanoseconds = 500;
}

TeamBarrier::TeamBarrier(int team)
    : team_(team), maxSpinNanoseconds_(static_cast<int>(1e3 * spinMicroseconds())),
      spinNanoseconds_(maxSpinNanoseconds_)
{
}

void TeamBarrier::wait()
{
    if (team_ <= 1)
        return;
    const int generation = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == team_ - 1)
    {
        // The last to arrive releases the others.
        arrived_.store(0, std::memory_order_relaxed);
        generation_.fetch_add(1, std::memory_order_seq_cst);
        if (sleepers_.load(std::memory_order_seq_cst) > 0)
            wakeAll(generation_);
        return;
    }
    using Clock = std::chrono::steady_clock;
    const int budget = spinNanoseconds_.load(std::memory_order_relaxed);
    const auto limit = std::chrono::nanoseconds(std::max(budget, probeNanoseconds));
    const auto start = Clock::now();
    for (int k = 1;; ++k)
    {
        if (generation_.load(std::memory_order_acquire) != generation)
        {
            // Released while spinning: spin longer next time.
            spinNanoseconds_.store(std::min(maxSpinNanoseconds_, 2 * budget + probeNanoseconds),
                                   std::memory_order_relaxed);
            return;
        }
        relax();
        if ((k & 15) == 0 && Clock::now() - start >= limit)
            break;
    }
    spinNanoseconds_.store(budget / 2, std::memory_order_relaxed);
    // Counted before the check, so that the releasing thread, which bumps
    // the generation before it reads the count, either sees this sleeper
    // or this check sees its new generation.
    sleepers_.fetch_add(1, std::memory_order_seq_cst);
    while (generation_.load(std::memory_order_seq_cst) == generation)
        sleepWhile(generation_, generation);
    sleepers_.fetch_sub(1, std::memory_order_relaxed);
}

} // namespace isph
