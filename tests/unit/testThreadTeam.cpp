// ThreadTeam: every thread index once per run at OpenMP's thread count, a barrier that
// holds every thread until all arrived, nested runs alone, exceptions carried to the
// caller, reductions in thread order, and waits that sleep instead of holding the core.
#include "nami/core/ThreadTeam.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <ctime>
#include <omp.h>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace nami;

namespace {
// omp_set_num_threads(threads) for a scope.
struct ThreadCount {
    int before = omp_get_max_threads();
    explicit ThreadCount(int threads) { omp_set_num_threads(threads); }
    ~ThreadCount() { omp_set_num_threads(before); }
};
// CPU seconds the calling thread has used.
double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
} // namespace

TEST(ThreadTeam, EachThreadOnceAtTheSetCount) {
    for (const int threads : {1, 3, 2, 4}) { // (the team resized up, down, up)
        const ThreadCount count(threads);
        for (int run = 0; run < 50; ++run) {
            std::vector<std::atomic<int>> calls(8);
            std::atomic<int> seenThreads{0};
            ThreadTeam::shared().run([&](int t, int n) {
                ++calls[std::size_t(t)];
                seenThreads = n;
            });
            ASSERT_EQ(seenThreads, threads);
            for (int t = 0; t < 8; ++t)
                ASSERT_EQ(calls[std::size_t(t)], t < threads ? 1 : 0) << "thread " << t;
        }
    }
}

TEST(ThreadTeam, BarrierHoldsEveryThreadUntilAllArrived) {
    const ThreadCount count(3);
    ThreadTeam& team = ThreadTeam::shared();
    for (int run = 0; run < 20; ++run) {
        std::vector<std::atomic<int>> written(3);
        std::atomic<int> missing{0};
        team.run([&](int t, int) {
            if (t == run % 3) // one thread late to the barrier
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
            written[std::size_t(t)] = 1;
            team.barrier();
            for (auto& w : written)
                missing += w == 0;
            team.barrier(); // (and a second one in the same run)
            written[std::size_t(t)] = 2;
        });
        EXPECT_EQ(missing, 0) << "a thread passed the barrier before all had written";
        for (auto& w : written)
            EXPECT_EQ(w, 2);
    }
}

TEST(ThreadTeam, NestedRunRunsOnItsCallerAlone) {
    const ThreadCount count(2);
    std::atomic<int> innerCalls{0}, innerThreads{0};
    ThreadTeam::shared().run([&](int, int) {
        ThreadTeam::shared().run([&](int t, int n) {
            ++innerCalls;
            innerThreads += n;
            EXPECT_EQ(t, 0);
            ThreadTeam::shared().barrier(); // (alone: returns at once)
        });
    });
    EXPECT_EQ(innerCalls, 2); // one per outer thread
    EXPECT_EQ(innerThreads, 2);
}

TEST(ThreadTeam, ExceptionReachesTheCallerAndTheTeamGoesOn) {
    const ThreadCount count(2);
    for (const int thrower : {1, 0}) {
        EXPECT_THROW(ThreadTeam::shared().run([&](int t, int) {
            if (t == thrower) throw std::runtime_error("from thread " + std::to_string(t));
        }),
                     std::runtime_error);
        std::atomic<int> calls{0};
        ThreadTeam::shared().run([&](int, int) { ++calls; });
        EXPECT_EQ(calls, 2);
    }
}

TEST(ThreadTeam, ReductionsCombineInThreadOrder) {
    const ThreadCount count(4);
    const std::string joined = reduceOverThreads<std::string>(
        [](int t, int) { return std::to_string(t); },
        [](const std::string& a, const std::string& b) { return a + b; });
    EXPECT_EQ(joined, "0123");
    std::vector<int> visits(1000, 0);
    threadLoop(1000, [&](long i) { ++visits[std::size_t(i)]; });
    for (const int v : visits)
        ASSERT_EQ(v, 1);
}

// A thread that waits long (here 0.1 s for a thread that is busy elsewhere) spins a while
// and then sleeps: it must not hold its core (which, with another run on the machine, the
// thread it waits for may need), at a barrier, at the end of a run, or between runs. Each
// wait's CPU time must stay under a fifth of the time it waited (spinning or yielding
// through it, it would use all of it).
TEST(ThreadTeam, LongWaitsSleepInsteadOfHoldingTheCore) {
    const ThreadCount count(2);
    ThreadTeam& team = ThreadTeam::shared();
    const auto busyElsewhere = std::chrono::milliseconds(100);
    for (const int late : {0, 1}) { // the barrier: the other thread waits for 'late'
        std::atomic<double> waitCpu{-1};
        team.run([&](int t, int) {
            const double before = threadCpuSeconds();
            if (t == late) std::this_thread::sleep_for(busyElsewhere);
            team.barrier();
            if (t != late) waitCpu = threadCpuSeconds() - before;
        });
        EXPECT_LT(waitCpu.load(), 0.02) << "the barrier's wait for thread " << late;
    }
    // The end of a run: the caller (thread 0) waits for thread 1 to finish.
    const double before = threadCpuSeconds();
    team.run([&](int t, int) {
        if (t == 1) std::this_thread::sleep_for(busyElsewhere);
    });
    EXPECT_LT(threadCpuSeconds() - before, 0.02) << "the end of the run";
    // Between runs: the worker waits while the caller does serial work.
    std::atomic<double> workerCpu{-1};
    team.run([&](int t, int) {
        if (t == 1) workerCpu = threadCpuSeconds();
    });
    std::this_thread::sleep_for(busyElsewhere);
    team.run([&](int t, int) {
        if (t == 1) workerCpu = threadCpuSeconds() - workerCpu;
    });
    EXPECT_LT(workerCpu.load(), 0.02) << "the worker between runs";
}
