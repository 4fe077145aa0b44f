// coreRoundTrip: how long a cache line takes to go from one core to another and back, in
// nanoseconds: two threads on the first two CPUs this process may use hand a counter to
// each other through two atomics, 200,000 times, and the mean round trip is printed.
// bench/damBreak runs it before and after every timed run, its own and its peers': on a VM
// whose vCPUs move between placements (this project's: 90-160 ns in one, 450-650 ns in the
// other, every few minutes) a two-thread run's time depends on it, so a row says where it ran.
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

namespace {
alignas(64) std::atomic<int> ping{0};
alignas(64) std::atomic<int> pong{0};
constexpr int trips = 200000;

// The k-th CPU of this process's affinity set (-1 if it has fewer).
int allowedCpu(int k) {
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) != 0) return -1;
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
        if (CPU_ISSET(cpu, &set) && k-- == 0) return cpu;
    return -1;
}
void pinTo(int cpu) {
    if (cpu < 0) return;
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    sched_setaffinity(0, sizeof set, &set);
}
} // namespace

int main() {
    const int first = allowedCpu(0), second = allowedCpu(1);
    if (second < 0) {
        std::fprintf(stderr, "coreRoundTrip: fewer than two CPUs to run on\n");
        return 1;
    }
    std::thread partner([=] {
        pinTo(second);
        for (int i = 1; i <= trips; ++i) {
            while (ping.load(std::memory_order_acquire) != i) {
            }
            pong.store(i, std::memory_order_release);
        }
    });
    pinTo(first);
    const auto start = std::chrono::steady_clock::now();
    for (int i = 1; i <= trips; ++i) {
        ping.store(i, std::memory_order_release);
        while (pong.load(std::memory_order_acquire) != i) {
        }
    }
    const std::chrono::duration<double, std::nano> took = std::chrono::steady_clock::now() - start;
    partner.join();
    std::printf("%.0f\n", took.count() / trips);
    return 0;
}
