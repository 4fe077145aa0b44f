#include "nami/core/RunQueueDelay.hpp"

#include <algorithm>
#include <cstdio>
#ifdef __linux__
#include <fcntl.h>
#include <unistd.h>
#endif

namespace nami {

RunQueueDelay::~RunQueueDelay() {
#ifdef __linux__
    if (fd_ >= 0) close(fd_);
#endif
}

// schedstat: "<ns on a core> <ns waiting on a run queue> <time slices>".
bool RunQueueDelay::readQueued(long long& ns) const {
#ifdef __linux__
    char text[96];
    const ssize_t got = fd_ >= 0 ? pread(fd_, text, sizeof text - 1, 0) : -1;
    if (got <= 0) return false;
    text[got] = 0;
    long long running = 0;
    return std::sscanf(text, "%lld %lld", &running, &ns) == 2;
#else
    (void)ns;
    return false;
#endif
}

double RunQueueDelay::sinceLastCall() {
    const auto now = std::chrono::steady_clock::now();
    if (reader_ != std::this_thread::get_id()) { // (the file is the opening thread's)
#ifdef __linux__
        if (fd_ >= 0) close(fd_);
        fd_ = open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
#endif
        reader_ = std::this_thread::get_id();
        if (!readQueued(queuedNs_)) queuedNs_ = -1;
        at_ = now;
        return 0;
    }
    long long queued = 0;
    if (queuedNs_ < 0 || !readQueued(queued)) return 0;
    const double wallNs = std::chrono::duration<double, std::nano>(now - at_).count();
    const double share = wallNs > 0 ? double(queued - queuedNs_) / wallNs : 0;
    queuedNs_ = queued, at_ = now;
    return std::clamp(share, 0.0, 1.0);
}

} // namespace nami
