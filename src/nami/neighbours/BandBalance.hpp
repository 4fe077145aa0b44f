#pragma once
// BandBalance: each thread's share of a pass's work, learnt from the speeds the threads
// showed in the passes before. Cores do not all run at one speed: on this project's 2-core
// VM one core ran the dam break (dx 0.02, one thread, pinned) in 5.1 s and the other in
// 6.4 s, an hour later in 6.3 and 6.6 s (a hybrid CPU's fast and slow cores differ too). Equal
// shares leave the fast thread waiting for the slow one at every pass; shares that follow the
// measured speeds do not. Which thread visits which band changes no sum (each particle's terms
// arrive in a fixed order), so the balance moves time, not results.
#include <algorithm>
#include <vector>

namespace nami {

class BandBalance {
public:
    // Where thread t of 'threads' begins, as a fraction of the work: equal shares until
    // passes on as many threads were measured.
    double start(int t, int threads) const {
        if (int(share_.size()) != threads) return double(t) / threads;
        double before = 0;
        for (int k = 0; k < t; ++k)
            before += share_[std::size_t(k)];
        return t >= threads ? 1.0 : before;
    }
    // Before a pass on 'threads' threads, by one thread, before any record().
    void prepare(int threads) {
        if (int(speed_.size()) != threads) speed_.assign(std::size_t(threads), 0.0);
    }
    // After it, each thread its own: thread t did 'work' (estimated units) in 'seconds'.
    void record(int t, double work, double seconds) {
        speed_[std::size_t(t)] = seconds > 0 && work > 0 ? work / seconds : 0.0;
    }
    // Then, by one thread: the shares move a quarter of the way to the speeds' (a pass is
    // a few hundred microseconds, its timing noisy), none below a quarter of an equal
    // share (so that every thread goes on being measured); unchanged when a thread had no
    // work to time.
    void update(int threads) {
        if (int(speed_.size()) != threads) return;
        double total = 0;
        for (const double s : speed_)
            if (s <= 0)
                return;
            else
                total += s;
        if (int(share_.size()) != threads) share_.assign(std::size_t(threads), 1.0 / threads);
        double sum = 0;
        for (int k = 0; k < threads; ++k) {
            double& s = share_[std::size_t(k)];
            s = std::max(0.25 / threads, 0.75 * s + 0.25 * speed_[std::size_t(k)] / total);
            sum += s;
        }
        for (double& s : share_)
            s /= sum;
    }

private:
    std::vector<double> share_, speed_;
};

} // namespace nami
