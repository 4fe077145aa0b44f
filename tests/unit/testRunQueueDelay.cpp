// RunQueueDelay: a thread alone on its core is not queued; one sharing its core with a busy
// thread waits for it about half the time.
#include "nami/core/RunQueueDelay.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>
#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

using namespace nami;

namespace {
void busyFor(std::chrono::milliseconds span) {
    const auto end = std::chrono::steady_clock::now() + span;
    while (std::chrono::steady_clock::now() < end) {
    }
}
} // namespace

TEST(RunQueueDelay, HalfTheTimeQueuedOnACoreSharedWithABusyThread) {
#ifdef __linux__
    if (!std::ifstream("/proc/thread-self/schedstat")) GTEST_SKIP() << "no schedstat";
    cpu_set_t before;
    ASSERT_EQ(pthread_getaffinity_np(pthread_self(), sizeof before, &before), 0);
    int core = 0;
    while (!CPU_ISSET(core, &before))
        ++core;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(core, &one);
    ASSERT_EQ(pthread_setaffinity_np(pthread_self(), sizeof one, &one), 0);

    RunQueueDelay delay;
    EXPECT_EQ(delay.sinceLastCall(), 0); // (the first call starts the count)
    busyFor(std::chrono::milliseconds(200));
    const double alone = delay.sinceLastCall();

    std::atomic<bool> stop{false};
    std::thread rival([&] {
        pthread_setaffinity_np(pthread_self(), sizeof one, &one);
        while (!stop.load(std::memory_order_relaxed)) {
        }
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(20)); // (the rival running)
    delay.sinceLastCall();
    busyFor(std::chrono::milliseconds(400)); // wall time: half of it on the core
    const double shared = delay.sinceLastCall();
    stop = true;
    rival.join();
    pthread_setaffinity_np(pthread_self(), sizeof before, &before);

    std::printf("queued share alone %.3f, sharing its core with a busy thread %.3f\n", alone,
                shared);
    EXPECT_LT(alone, 0.2);
    EXPECT_GT(shared, 0.3);
    EXPECT_LT(shared, 0.8); // (0.67 if a third thread, of another process, joins the core)
#else
    GTEST_SKIP() << "Linux only";
#endif
}
