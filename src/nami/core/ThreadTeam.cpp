#include "nami/core/ThreadTeam.hpp"

#include <algorithm>
#include <omp.h>
#ifdef __linux__
#include <climits>
#include <linux/futex.h>
#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace nami {

namespace {
// The threads of the run this thread works in (0: none): a body's barrier() and a run
// from inside a body read it.
thread_local int runThreads = 0;
struct RunningIn { // runThreads set for a scope, then restored
    int saved;
    explicit RunningIn(int threads) : saved(runThreads) { runThreads = threads; }
    ~RunningIn() { runThreads = saved; }
};
// The cores this process may run on (its affinity mask, as nproc counts them).
int usableCores() {
#ifdef __linux__
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
#endif
    return std::max(1, int(std::thread::hardware_concurrency()));
}
} // namespace

namespace waiting {
void sleepUnless(int seen) {
#ifdef __linux__
    // (returns at once if 'posted' no longer reads 'seen', or on a signal: the wait loops)
    syscall(SYS_futex, reinterpret_cast<int*>(&posted), FUTEX_WAIT_PRIVATE, seen, nullptr, nullptr,
            0);
#else
    (void)seen;
    std::this_thread::yield();
#endif
}
void wakeAll() {
    posted.fetch_add(1, std::memory_order_release);
#ifdef __linux__
    syscall(SYS_futex, reinterpret_cast<int*>(&posted), FUTEX_WAKE_PRIVATE, INT_MAX, nullptr,
            nullptr, 0);
#endif
}
} // namespace waiting

ThreadTeam& ThreadTeam::shared() {
    static ThreadTeam team;
    return team;
}

int ThreadTeam::maxThreads() {
    return std::max(1, omp_get_max_threads());
}

double emptyRunSeconds(int runs) {
    if (ThreadTeam::maxThreads() < 2 || runs < 1) return 0;
    ThreadTeam& team = ThreadTeam::shared();
    team.run([](int, int) {}); // (the workers started, if this is the first run)
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < runs; ++k)
        team.run([](int, int) {});
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    return took.count() / runs;
}

ThreadTeam::~ThreadTeam() {
    resize(1);
}

// Stops the workers, then starts threads - 1 new ones.
void ThreadTeam::resize(int threads) {
    if (!workers_.empty()) {
        stop_ = true;
        generation_.fetch_add(1, std::memory_order_release);
        wakeSleepers();
        for (std::thread& w : workers_)
            w.join();
        workers_.clear();
        stop_ = false;
    }
    threads_ = threads;
    errors_.assign(std::size_t(threads), nullptr);
    // (each worker waits for the generation after this one: a run posted before the
    // thread got going is not missed)
    const unsigned seen = generation_.load();
    for (int t = 1; t < threads; ++t)
        workers_.emplace_back([this, t, seen] { work(t, seen); });
}

void ThreadTeam::runJob(Job job, void* body) {
    const int threads = maxThreads();
    bool expected = false;
    if (runThreads != 0 || threads == 1 || !busy_.compare_exchange_strong(expected, true)) {
        const RunningIn alone(1); // one thread, or nested, or the team in use elsewhere
        job(body, 0, 1);
        return;
    }
    struct Release { // (the team is free again however this ends)
        std::atomic<bool>& busy;
        ~Release() { busy.store(false); }
    } release{busy_};
    if (threads != threads_) {
        resize(threads);
        usableCores_ = usableCores();
        adaptSpins();
    } else if (++runsSinceProbe_ >= 64) {
        adaptSpins();
    }
    job_ = job, body_ = body;
    finished_.store(0, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    wakeSleepers();
    try {
        const RunningIn running(threads);
        job(body, 0, threads);
    } catch (...) {
        errors_[0] = std::current_exception();
    }
    spinUntil([&] { return finished_.load(std::memory_order_acquire) == threads - 1; });
    for (std::exception_ptr& e : errors_)
        if (e) {
            const std::exception_ptr first = e;
            for (std::exception_ptr& other : errors_)
                other = nullptr;
            std::rethrow_exception(first);
        }
}

// At most every 20 ms (a step of a small case is ~1 ms, of some 20 runs): the caller's
// share of time queued for a core since the last look tells whether the cores are shared.
void ThreadTeam::adaptSpins() {
    runsSinceProbe_ = 0;
    const auto now = std::chrono::steady_clock::now();
    if (now - probedAt_ >= std::chrono::milliseconds(20)) {
        probedAt_ = now;
        coresShared_ = queueDelay_.sinceLastCall() > 0.05;
    }
    yieldsBeforeSleep.store(threads_ > usableCores_ ? 1000 : 0, std::memory_order_relaxed);
    spinsBeforeSleep.store(threads_ > usableCores_ ? 0
                           : coresShared_          ? 200
                                                   : 20000,
                           std::memory_order_relaxed);
}

void ThreadTeam::work(int t, unsigned seen) {
    for (;;) {
        // Spin a while (the next section of a step follows within microseconds; twice a
        // wait's turns, as the caller may run a short serial loop in between), then sleep
        // (the master is writing output, or the run is over).
        spinUntil([&] { return generation_.load(std::memory_order_acquire) != seen; },
                  2 * spinsBeforeSleep.load(std::memory_order_relaxed));
        seen = generation_.load(std::memory_order_acquire);
        if (stop_) return;
        try {
            const RunningIn running(threads_);
            job_(body_, t, threads_);
        } catch (...) {
            errors_[std::size_t(t)] = std::current_exception();
        }
        finished_.fetch_add(1, std::memory_order_release);
        wakeSleepers();
    }
}

int ThreadTeam::threadsOfRun() {
    return std::max(runThreads, 1);
}

void ThreadTeam::barrier() {
    if (runThreads <= 1) return;
    const unsigned generation = barrierGeneration_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == threads_ - 1) {
        arrived_.store(0, std::memory_order_relaxed);
        barrierGeneration_.store(generation + 1, std::memory_order_release);
        wakeSleepers();
        return;
    }
    spinUntil([&] { return barrierGeneration_.load(std::memory_order_acquire) != generation; });
}

} // namespace nami
