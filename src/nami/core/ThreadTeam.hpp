#pragma once
// ThreadTeam: the solver's threads, kept waiting for work by spinning between the parallel
// sections of a step (asleep once a wait outlasts its spins: spinUntil), and the loops the
// solver runs on them (threadLoop, reduceOverThreads).
// Why not OpenMP's own regions: on this project's VM (a PVM guest, where a system call
// costs 1-2 us) libgomp enters the kernel (futex) at every region's start and every
// barrier, even with its threads spinning: an empty region took 3.3 us and a barrier 1.6
// us against 0.2 us for a barrier spinning in user space (measured, 2 threads); a step of
// the dam break (dx 0.02, 7,032 particles, ~0.65 ms on 2 threads) made 47 futex calls,
// and the cheap per-particle loops between the passes ran no faster on two threads than
// on one. On this team the run takes ~10 % less on two threads (bench/README.md).
// The team's size follows OpenMP's setting (omp_get_max_threads(): OMP_NUM_THREADS,
// omp_set_num_threads), read at each run(), so a change between runs takes effect.
#include "nami/core/RunQueueDelay.hpp"

#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <thread>
#include <type_traits>
#include <vector>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace nami {

class ThreadTeam {
public:
    // The process's team.
    static ThreadTeam& shared();
    // body(t, threads) on each of 'threads' threads (t = 0 the caller's), returning when
    // all are done; an exception thrown by any of them is rethrown here (the first, by
    // thread order). Called from inside a body, or while another thread runs the team,
    // body(0, 1) runs on the caller alone (as a nested OpenMP region would).
    template <class Body> void run(Body&& body) {
        using B = std::remove_reference_t<Body>;
        runJob([](void* b, int t, int threads) { (*static_cast<B*>(b))(t, threads); },
               static_cast<void*>(&body));
    }
    // Inside a body: every thread of the run waits here for the others.
    void barrier();
    // Inside a body: the run's threads (the 'threads' its body was called with); 1 outside.
    static int threadsOfRun();
    // The most threads a run takes: OpenMP's setting.
    static int maxThreads();
    ~ThreadTeam();

private:
    using Job = void (*)(void*, int, int);
    void runJob(Job job, void* body);
    void resize(int threads);
    void work(int t, unsigned seen); // a worker's loop, from generation 'seen' on
    void adaptSpins();               // spinsBeforeSleep for the cores' present use

    std::vector<std::thread> workers_;
    std::atomic<bool> busy_{false}; // a run in progress
    // What a run posts to the workers, on one cache line: the workers read it all once the
    // generation moves. What they post back, and each barrier's counts, on lines of their
    // own: a line the workers write while the caller reads the next run's job from it would
    // cross between the cores once more per run.
    // (generation_: one more at each run, and at the workers' stop)
    alignas(64) std::atomic<unsigned> generation_{0};
    bool stop_ = false;
    Job job_ = nullptr;
    void* body_ = nullptr;
    int threads_ = 1;                          // of the current run: workers_.size() + 1
    alignas(64) std::atomic<int> finished_{0}; // workers done with the current run
    alignas(64) std::atomic<int> arrived_{0};  // at the current barrier
    alignas(64) std::atomic<unsigned> barrierGeneration_{0};
    alignas(64) std::vector<std::exception_ptr> errors_; // per thread (a line on from the counts)
    int usableCores_ = 1;                                // at the last resize
    bool coresShared_ = false;                           // the caller queued for its core lately
    unsigned runsSinceProbe_ = 0;
    std::chrono::steady_clock::time_point probedAt_{};
    RunQueueDelay queueDelay_; // the caller's (the thread that runs the team)
};

// One turn of a spin-wait (tells the core it spins: the other hardware thread or, under a
// hypervisor, the other guest gets the cycles).
inline void spinPause() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
}
// How many turns a wait spins, then yields the core, before it goes to sleep (set by the
// team, adaptSpins): ~0.6 ms of spinning (20,000 pauses of ~30 ns) while the team has its
// cores to itself; 200 turns (~6 us) while its caller queues for a core more than 5 % of
// the time (other work shares the cores: a spinning thread holds the core that the thread
// it waits for, or the other work, needs); with more threads than the cores the process
// may use, no spin and 1,000 yields (the thread waited for is then likely queued on the
// same core: the dam break on 4 threads on 2 cores took 43.6 s spinning, 5.0 s on one
// thread; sleeping at once 10.3-11.4 s, after 1,000 yields 6.7-7.9 s, yielding for ever
// 7.1-8.9 s).
// Dam break dx 0.02, two runs of 2 threads at once on 2 cores: 136 s each with 20,000
// turns, 27 s with 2,000, 14.8 s with 300, 14.5 s with none; one such run alone 5.7, 6.8,
// 7.3, 7.9 s (bench/README.md, bench/sharedCores).
inline std::atomic<int> spinsBeforeSleep{20000};
inline std::atomic<int> yieldsBeforeSleep{0};

// Sleeping waits: a wait that has spun its turns sleeps (Linux: a futex) until an event it
// may be waiting for is posted (wakeSleepers). Asleep, it frees its core, and the kernel
// then moves a thread that was queued behind another process's onto it: with two runs at
// once on two cores, a thread spinning (or yielding, which leaves the core busy) while the
// thread it waits for sat queued behind the other run's made each run several times slower
// than the two one after the other (bench/README.md). Uncontended, a wait seldom spins
// its turns out, and the event's poster pays a fence and a load.
namespace waiting {
inline std::atomic<int> sleepers{0}; // waits asleep or about to be
inline std::atomic<int> posted{0};   // events posted while some wait slept: the futex word
void sleepUnless(int seen);          // asleep while 'posted' still reads 'seen'
void wakeAll();                      // one more posted, the sleepers woken
} // namespace waiting
// After a store that may end a wait (release), so that a wait gone to sleep wakes.
inline void wakeSleepers() {
    std::atomic_thread_fence(std::memory_order_seq_cst);
    if (waiting::sleepers.load(std::memory_order_relaxed) > 0) waiting::wakeAll();
}
// Until done(): spins its turns, then yields its turns (a team with more threads than
// cores), then sleeps until woken, as often as it takes.
template <class Done> inline void spinUntil(Done&& done, int spins) {
    const int yields = spins + yieldsBeforeSleep.load(std::memory_order_relaxed);
    for (int turn = 0; !done(); ++turn) {
        if (turn < spins) {
            spinPause();
            continue;
        }
        if (turn < yields) {
            std::this_thread::yield();
            continue;
        }
        waiting::sleepers.fetch_add(1, std::memory_order_relaxed);
        // (either this wait's done() below sees the store that ends it, or its poster's
        // wakeSleepers sees this sleeper: a fence on each side)
        std::atomic_thread_fence(std::memory_order_seq_cst);
        const int seen = waiting::posted.load(std::memory_order_acquire);
        if (!done()) waiting::sleepUnless(seen);
        waiting::sleepers.fetch_sub(1, std::memory_order_relaxed);
    }
}
template <class Done> inline void spinUntil(Done&& done) {
    spinUntil(done, spinsBeforeSleep.load(std::memory_order_relaxed));
}

// The mean wall time of a run of the shared team with an empty body, over 'runs' runs: the
// hand-over to the workers and back, which the distance between the cores sets, not the code
// (on this project's 2-core VM 0.1-0.2 us in one placement of its two vCPUs, 0.5-0.9 us in
// another, where the dam break at dx 0.02 on two threads takes 1.5 against 1.75 s). 0 on
// one thread. The solver's log gives it (TimeLoop), the benchmarks read it there.
double emptyRunSeconds(int runs = 2000);

// The part [begin, end) of [0, n) thread t of 'threads' takes: equal consecutive chunks.
struct IndexRange {
    long begin, end;
};
inline IndexRange equalChunk(long n, int t, int threads) {
    return {n * t / threads, n * (t + 1) / threads};
}

// body(i) for i in [0, n) on the shared team, each thread over one equal chunk; serially
// below 'minParallel' items (too little work to share).
template <class Body> void threadLoop(long n, Body&& body, long minParallel = 0) {
    if (n < minParallel) {
        for (long i = 0; i < n; ++i)
            body(i);
        return;
    }
    ThreadTeam::shared().run([&](int t, int threads) {
        const auto [begin, end] = equalChunk(n, t, threads);
        for (long i = begin; i < end; ++i)
            body(i);
    });
}

// Each thread's part(t, threads), combined in thread order: combine(partial_0, partial_1),
// then with partial_2, ... (a fixed order for a given thread count).
template <class T, class Part, class Combine> T reduceOverThreads(Part&& part, Combine&& combine) {
    struct alignas(64) Slot { // (one cache line each: no false sharing)
        T value;
    };
    std::vector<Slot> slots(std::size_t(ThreadTeam::maxThreads()));
    int used = 1;
    ThreadTeam::shared().run([&](int t, int threads) {
        if (t == 0) used = threads;
        slots[std::size_t(t)].value = part(t, threads);
    });
    T result = slots[0].value;
    for (int t = 1; t < used; ++t)
        result = combine(result, slots[std::size_t(t)].value);
    return result;
}

} // namespace nami
