// The bands' share-out over the threads (forEachInBands, particleRange): every band visited
// once, never two bands beside each other at once, an odd band after both even bands beside
// it; the pass's own loops once over each thread's particles, around the bands; the
// per-particle loops over the threads' stretches; the walls' shares (the wall pressure's).
#include "ScatteredParticles.hpp"
#include "nami/neighbours/CellStencil.hpp"
#include "nami/particles/Particles.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <vector>

using namespace nami;
using nami::test::scattered;

namespace {
// 6,000 particles scattered over 4 m x 0.5 m and their stencil (search radius 0.04 m: bands
// enough to share out over four threads).
struct ScatteredStencil {
    Particles pa;
    CellStencil stencil;
    explicit ScatteredStencil(unsigned seed) : pa(scattered(6000, 4.0, 0.5, 0.04, seed)) {
        stencil.build(pa.x, pa.z, pa.type, 0.04);
    }
};
} // namespace

// forEachInBands hands out every band once, never two neighbouring bands at the same time,
// and an odd band only once both even bands beside it are done (what makes each particle's
// terms arrive in one order, whatever the thread count). Checked from the order of the bands'
// starts and ends on 1 to 4 threads, each band's visits made slow enough that the threads
// overlap.
TEST(CellStencil, BandsBesideEachOtherNeverRunAtOnce) {
    const ScatteredStencil scene(77u);
    const Particles& pa = scene.pa;
    const CellStencil& stencil = scene.stencil;
    const std::vector<int>& bands = stencil.bands();
    const int count = int(bands.size()) - 1;
    ASSERT_GE(count, 16);
    std::vector<int> bandOf(pa.size());
    for (int k = 0; k < count; ++k)
        for (int i = bands[std::size_t(k)]; i < bands[std::size_t(k) + 1]; ++i)
            bandOf[std::size_t(i)] = k;
    const int before = omp_get_max_threads();
    for (int threads = 1; threads <= 4; ++threads) {
        omp_set_num_threads(threads);
        std::atomic<long> clock{0};
        std::vector<std::atomic<long>> began(static_cast<std::size_t>(count)),
            ended(static_cast<std::size_t>(count));
        std::vector<std::atomic<int>> visits(static_cast<std::size_t>(pa.size()));
        for (auto& t : began)
            t = -1;
        for (auto& t : ended)
            t = -1;
        for (auto& v : visits)
            v = 0;
        forEachInBands(stencil, [&](int i) {
            const std::size_t k = std::size_t(bandOf[std::size_t(i)]);
            if (i == bands[k]) began[k] = clock++;
            ++visits[std::size_t(i)];
            volatile double slow = 0;
            for (int s = 0; s < 2000; ++s)
                slow = slow + std::sqrt(double(s));
            if (i + 1 == bands[k + 1]) ended[k] = clock++;
        });
        for (std::size_t i = 0; i < pa.size(); ++i)
            ASSERT_EQ(visits[i], 1) << "particle " << i << ", " << threads << " threads";
        for (int k = 0; k + 1 < count; ++k) {
            const std::size_t a = std::size_t(k), b = a + 1;
            EXPECT_TRUE(ended[a] < began[b] || ended[b] < began[a])
                << "bands " << k << " and " << k + 1 << " ran at once on " << threads << " threads";
            const std::size_t odd = k % 2 ? a : b, even = k % 2 ? b : a;
            EXPECT_LT(ended[even], began[odd]) << "odd band " << odd << " began before even band "
                                               << even << " ended on " << threads << " threads";
        }
    }
    omp_set_num_threads(before);
}

// forEachInBands' loops of the pass's own, in its run of the team: before(t, begin, end) and
// after(t, begin, end) once on each thread over its particles (its particleRange as the pass
// began: together once over every particle), every before ahead of every band's visits (a
// pass's first loop fills what its pairs read) and every after behind them all (its last loop
// reads complete sums). Checked from a shared clock on 1 to 4 threads.
static void keepMax(std::atomic<long>& a, long v) {
    for (long seen = a.load(); seen < v && !a.compare_exchange_weak(seen, v);) {
    }
}
static void keepMin(std::atomic<long>& a, long v) {
    for (long seen = a.load(); seen > v && !a.compare_exchange_weak(seen, v);) {
    }
}
TEST(CellStencil, PassLoopsRunAroundTheBandsOverEachThreadsParticles) {
    const ScatteredStencil scene(79u);
    const Particles& pa = scene.pa;
    const CellStencil& stencil = scene.stencil;
    const int n = int(pa.size());
    const int before = omp_get_max_threads();
    for (int threads = 1; threads <= 4; ++threads) {
        omp_set_num_threads(threads);
        std::vector<ParticleRange> expected;
        for (int t = 0; t < threads; ++t)
            expected.push_back(particleRange(&stencil, n, t, threads));
        std::atomic<long> clock{0}, lastBefore{-1}, firstVisit{1L << 60}, lastVisit{-1},
            firstAfter{1L << 60};
        std::vector<std::atomic<int>> befores(static_cast<std::size_t>(n)),
            afters(static_cast<std::size_t>(n));
        for (std::size_t i = 0; i < std::size_t(n); ++i)
            befores[i] = 0, afters[i] = 0;
        std::vector<int> wrongThread;
        std::mutex wrongLock;
        auto ownLoop = [&](std::vector<std::atomic<int>>& calls, int t, int begin, int end) {
            if (begin != expected[std::size_t(t)].begin || end != expected[std::size_t(t)].end) {
                const std::lock_guard<std::mutex> lock(wrongLock);
                wrongThread.push_back(t);
            }
            for (int i = begin; i < end; ++i)
                ++calls[std::size_t(i)];
        };
        forEachInBands(
            stencil,
            [&](int) {
                const long c = clock++;
                keepMin(firstVisit, c), keepMax(lastVisit, c);
            },
            [&](int t, int begin, int end) {
                ownLoop(befores, t, begin, end);
                keepMax(lastBefore, clock++);
            },
            [&](int t, int begin, int end) {
                keepMin(firstAfter, clock++);
                ownLoop(afters, t, begin, end);
            });
        for (std::size_t i = 0; i < std::size_t(n); ++i) {
            ASSERT_EQ(befores[i], 1) << "particle " << i << ", " << threads << " threads";
            ASSERT_EQ(afters[i], 1) << "particle " << i << ", " << threads << " threads";
        }
        EXPECT_TRUE(wrongThread.empty())
            << "a thread's loop not over its particleRange, " << threads << " threads";
        EXPECT_LT(lastBefore, firstVisit) << threads << " threads";
        EXPECT_LT(lastVisit, firstAfter) << threads << " threads";
    }
    omp_set_num_threads(before);
}

// The per-particle loops' ranges: on each thread count they cover the particles once, in
// order, and each thread's is the particles of the bands it takes in forEachInBands (its
// stretch); without a stencil for these particles, equal chunks.
TEST(CellStencil, ParticleRangesAreTheThreadsStretches) {
    const ScatteredStencil scene(78u);
    const Particles& pa = scene.pa;
    const CellStencil& stencil = scene.stencil;
    const int n = int(pa.size());
    const std::vector<int>& bands = stencil.bands();
    for (int threads = 1; threads <= 4; ++threads) {
        int next = 0;
        for (int t = 0; t < threads; ++t) {
            const auto [begin, end] = particleRange(&stencil, n, t, threads);
            const auto [first, last] = stencil.stretch(t, threads);
            EXPECT_EQ(begin, next) << t << " of " << threads;
            EXPECT_EQ(begin, bands[std::size_t(first)]);
            EXPECT_EQ(end, bands[std::size_t(last)]);
            next = end;
        }
        EXPECT_EQ(next, n) << threads << " threads";
        const auto [begin, end] = particleRange(&stencil, n - 1, threads - 1, threads);
        EXPECT_EQ(end, n - 1) << "a stencil of other particles: equal chunks";
        EXPECT_EQ(begin, int(long(n - 1) * (threads - 1) / threads));
    }
    // The stretches share out the estimated work: on two threads each within one band of half.
    const auto [first, end] = stencil.stretch(0, 2);
    EXPECT_EQ(first, 0);
    const std::vector<double>& work = stencil.bandWorkBefore();
    const double half = 0.5 * work.back();
    EXPECT_LE(std::fabs(work[std::size_t(end)] - half),
              0.5 * (work[std::size_t(end) + 1] - work[std::size_t(end) - 1]));
    std::vector<int> visits(pa.size(), 0);
    forEachParticle(&stencil, n, [&](int i) { ++visits[std::size_t(i)]; });
    EXPECT_EQ(std::count(visits.begin(), visits.end(), 1), n);
}

// The walls' share-out (CellStencil::wallShare, the wall pressure's loop): consecutive
// shares of walls() that cover it once, with equal counts of the walls that have fluid in
// reach at first, then shares that follow the speeds the threads showed. A bed under water
// over its left third only: the walls of each thread's stretch would hold the wet ones
// unequally.
TEST(CellStencil, WallSharesHoldEqualCountsOfWetWallsThenFollowTheSpeeds) {
    Particles pa = scattered(6000, 4.0, 0.5, 0.04, 91u, 0.1);
    std::vector<std::size_t> keep; // (a subset in order: still in cell order)
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (!pa.isFluid(i) || pa.x[i] < 4.0 / 3) keep.push_back(i);
    pa.permute(keep);
    CellStencil stencil;
    stencil.build(pa.x, pa.z, pa.type, 0.04);
    const std::vector<int>& walls = stencil.walls();
    int wet = 0;
    for (const int w : walls)
        wet += stencil.fluidAmong(std::size_t(w));
    ASSERT_GT(wet, 100);
    ASSERT_LT(wet, int(walls.size()) / 2) << "the scene must hold dry walls";
    EXPECT_EQ(stencil.wetWalls({0, int(walls.size())}), wet);
    for (int threads = 1; threads <= 4; ++threads) {
        int next = 0;
        for (int t = 0; t < threads; ++t) {
            const CellStencil::WallShare s = stencil.wallShare(t, threads);
            EXPECT_EQ(s.first, next) << t << " of " << threads;
            EXPECT_LE(s.first, s.end);
            EXPECT_NEAR(stencil.wetWalls(s), double(wet) / threads, 1.0) << t << " of " << threads;
            next = s.end;
        }
        EXPECT_EQ(next, int(walls.size())) << threads << " threads";
    }
    // Thread 0 twice as fast as thread 1: its share moves a quarter of the way to 2/3.
    BandBalance& balance = stencil.wallBalance();
    balance.prepare(2);
    const int half = stencil.wetWalls(stencil.wallShare(0, 2));
    balance.record(0, half, 1e-5);
    balance.record(1, wet - half, 2e-5);
    balance.update(2);
    const double expected = wet * (0.75 * 0.5 + 0.25 * 2.0 / 3);
    EXPECT_NEAR(stencil.wetWalls(stencil.wallShare(0, 2)), expected, 2.0);
    EXPECT_EQ(stencil.wallShare(0, 2).end, stencil.wallShare(1, 2).first);
}
