#pragma once
// RunQueueDelay: the share of wall time the calling thread spent runnable but not running
// (queued behind other threads for a core), from Linux's /proc/thread-self/schedstat. The
// thread team reads it to tell whether the cores it runs on are its own or shared with
// other work (another run, other tests), and spins or sleeps in its waits accordingly.
// Where the file is missing (not Linux, schedstat not built in) it reads 0: the cores are
// taken to be the team's own.
#include <chrono>
#include <thread>

namespace nami {

class RunQueueDelay {
public:
    RunQueueDelay() = default;
    RunQueueDelay(const RunQueueDelay&) = delete;
    RunQueueDelay& operator=(const RunQueueDelay&) = delete;
    ~RunQueueDelay();
    // The queued share of the wall time since the previous call by this thread (0 at a
    // thread's first call, or where the delay cannot be read).
    double sinceLastCall();

private:
    int fd_ = -1;
    std::thread::id reader_;
    long long queuedNs_ = 0;
    std::chrono::steady_clock::time_point at_{};
    bool readQueued(long long& ns) const;
};

} // namespace nami
