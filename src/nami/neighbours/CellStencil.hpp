#pragma once
// CellStencil: the candidates of each particle's neighbourhood as at most five runs of
// consecutive particles in memory: the 5 x 5 cells around its cell, cells of half the
// search radius (a CellList of side cellSize(radius), particles in its cell order). Half
// cells: 5 x 5 of them cover (2.5 r)^2 against (3 r)^2 for 3 x 3 whole ones, 31 % fewer
// candidates. The interaction passes loop over
// these runs directly: contiguous loads the compiler turns into SIMD, no list to build or
// store (a neighbour list took ~120 bytes per particle and a sixth of the run time), at
// the price of visiting ~2.1 times as many candidates as there are neighbours (the kernel
// reads 0 beyond its support, so the extra candidates change no sum).
// The runs, and the order in which a pass visits them, are a function of the build
// positions and the order in memory alone, whatever the thread count.
// Each pair is visited once, from its lower index (forEachLaterCandidateBlock: the
// candidates after a particle in memory), both particles' shares summed there: half the pairs'
// arithmetic. The shares of the later particle are added to memory, so particles are visited in
// bands (consecutive lines of cells), an odd band after the even ones beside it, never two
// neighbouring bands at once (forEachInBands): a band writes to its own lines and the next
// band's first two, and each particle's sum takes its terms in one fixed order whatever the
// thread count.
#include "nami/core/Lanes.hpp"
#include "nami/core/ThreadTeam.hpp"
#include "nami/neighbours/BandBalance.hpp"

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <type_traits>
#include <vector>

namespace nami {

class CellList;

class CellStencil {
public:
    struct Runs {
        std::int16_t count = 0; // 1 to 5 (16 bits: openEnded fits beside it, 44 bytes a cell)
        // Whether the maxLaneCount - 1 particles after each run's end lie in cells three or
        // more cells away (beyond the kernel's radius from every particle of this cell until
        // the next build: two cells are radius + skin): a block reaching past a run's end
        // there adds exactly 0 from those lanes (the kernels vanish beyond their radius), so
        // the passes take a run's last candidates as a whole block, no weights (the stores
        // reach no farther than the weighted block did). Not so at the end of memory, nor
        // where the next line of cells holds its first particles near this cell (a short
        // line, or one empty below).
        bool openEnded = false;
        int first[5], last[5]; // [first[r], last[r]): particles in memory
    };
    static_assert(sizeof(Runs) == 44, "a cell's runs: 44 bytes (every cell of the grid has them)");
    static constexpr int reach = 2; // cells per search radius
    static double cellSize(double radius) { return radius / reach; }
    // Throws std::logic_error when the particles are not in cell order (memory sorted by
    // the cells of a CellList of side cellSize(radius) built from the same positions).
    void build(const std::vector<double>& x, const std::vector<double>& z,
               const std::vector<int>& type, double radius);
    // The same from cells already built on these positions (of side cellSize(radius); the
    // particles since sorted into their order).
    void build(const CellList& cells, const std::vector<double>& x, const std::vector<double>& z,
               const std::vector<int>& type);
    // The candidates of particle i (itself among them).
    const Runs& runs(std::size_t i) const { return cellRuns_[std::size_t(cellOf_[i])]; }
    // The bands: band k holds the particles [bands()[k], bands()[k + 1]). Each band spans
    // at least three lines and holds at least maxLaneCount (2-8) particles beyond its first
    // two lines (so that the blocks of a band's later runs, which may read up to maxLaneCount - 1
    // particles past a run, stop short of the band after next), and about 1/64 of the particles
    // with something to sum (fluid, and walls with fluid in reach).
    const std::vector<int>& bands() const { return bands_; }
    // The estimated work of the bands before band k (bandWorkBefore()[k], k up to the band
    // count): the blocks of later candidates of their particles with something to sum, and
    // one per such particle.
    const std::vector<double>& bandWorkBefore() const { return bandWorkBefore_; }
    // The bands [first, end) thread t of 'threads' takes in forEachInBands: consecutive bands,
    // split at the band boundaries nearest to the threads' shares of the estimated work
    // (balance(): equal at first, then as the passes measured the threads' speeds).
    struct Stretch {
        int first, end;
    };
    Stretch stretch(int t, int threads) const;
    // The threads' shares, which forEachInBands updates after each pass (kept over rebuilds;
    // a pass's sums do not depend on them).
    BandBalance& balance() const { return balance_; }
    // Whether any fluid particle is among them (a wall particle without one, far from the
    // water, has nothing to sum).
    bool fluidAmong(std::size_t i) const { return cellHasFluid_[std::size_t(cellOf_[i])] != 0; }
    // The wall particles, in memory order (the wall pressure's loop: 30 % of a tank's
    // particles, where a loop over all of them spent a fifth of that pass passing fluid by).
    const std::vector<int>& walls() const { return walls_; }
    // The walls [first, end) of walls() thread t of 'threads' takes in a loop over the walls
    // that works on those with fluid in reach alone (the wall pressure): its share of them
    // (wallBalance(): equal at first, then as the loops measured the threads' speeds). Not
    // the walls of its stretch: the stretches share the pair passes' work, of which the walls
    // are a part that moves as the water does (the wall pressure's loop over the walls of
    // each stretch, dam break dx 0.02, 2 threads: 22 us a step on one thread, from 8 to 40
    // on the other as the water reached the far wall).
    struct WallShare {
        int first, end;
    };
    WallShare wallShare(int t, int threads) const;
    // How many walls of [first, end) of walls() have fluid in reach.
    int wetWalls(WallShare s) const {
        return wetWallsBefore_[std::size_t(s.end)] - wetWallsBefore_[std::size_t(s.first)];
    }
    BandBalance& wallBalance() const { return wallBalance_; }
    // Whether any wall particle is among them (none: no pair of particle i's involves a wall).
    bool wallAmong(std::size_t i) const { return cellHasWall_[std::size_t(cellOf_[i])] != 0; }
    std::size_t size() const { return cellOf_.size(); }
    // 1 for a fluid particle, 0 for a wall's, per particle: the loops' weight for the
    // terms between fluid particles only (no branch on the type per candidate).
    const double* fluidWeight() const { return fluid_.data(); }
    // 1 for a fluid particle, 0 for a wall's, one byte each (noFluidAmong below).
    const std::uint8_t* fluidFlags() const { return fluidFlag_.data(); }
    // The same as S (double or float: the passes' precision).
    template <class S> const S* fluidWeightAs() const {
        if constexpr (std::is_same_v<S, float>)
            return fluidSingle_.data();
        else
            return fluid_.data();
    }
    // Frees the memory; build() makes it again.
    void release() {
        std::vector<int>().swap(cellOf_);
        std::vector<Runs>().swap(cellRuns_);
        std::vector<char>().swap(cellHasFluid_);
        std::vector<char>().swap(cellHasWall_);
        std::vector<double>().swap(fluid_);
        std::vector<float>().swap(fluidSingle_);
        std::vector<std::uint8_t>().swap(fluidFlag_);
        std::vector<int>().swap(bands_);
        std::vector<double>().swap(bandWorkBefore_);
        std::vector<int>().swap(countBefore_);
        std::vector<int>().swap(walls_);
        std::vector<int>().swap(wetWallsBefore_);
    }

private:
    std::vector<int> cellOf_;
    std::vector<Runs> cellRuns_;
    std::vector<char> cellHasFluid_, cellHasWall_;
    std::vector<double> fluid_;
    std::vector<float> fluidSingle_;
    std::vector<std::uint8_t> fluidFlag_; // 1 for a fluid particle, 0 for a wall's
    std::vector<int> bands_;
    std::vector<double> bandWorkBefore_;
    std::vector<int> countBefore_; // the builds' scratch, kept for the next build
    std::vector<int> walls_;
    std::vector<int> wetWallsBefore_; // walls() with fluid in reach before each place in it
    mutable BandBalance balance_, wallBalance_;
    void buildBands(const CellList& cells);
};

// The particles [begin, end) a thread takes in a per-particle loop (particleRange below).
struct ParticleRange {
    int begin, end;
};

// Calls visit(i) for every particle i, band by band, each band's particles in memory order
// by one thread. Band k writes to its own particles and the first two lines of band k + 1
// (see bands()), so two bands next to each other never run at once, and an odd band runs
// after the even bands on both its sides: each particle's terms arrive in the same order
// (its even band's, then its odd band's) whatever the thread count.
// Each thread takes one stretch of consecutive bands (stretch(): its share of the estimated
// work, the shares following the speeds the threads showed in the passes before, which each
// pass measures), so that its particles stay in its core's caches from pass to pass.
// Within it: its last band first if that is even (the next thread's first band may wait for
// it), then the even bands in order, each odd band k right after even band k + 3 (its two
// neighbours done by then), and its first band last if that is odd (it waits for the
// previous thread's last). A thread only ever waits for a band another thread takes first.
// (Bands handed out one at a time, in two phases, even then odd: on two threads ~15 % of the
// time in OpenMP's waits, and the particles moved from core to core at every pass.)
// With a pass's own loops in the same run of the team (a run's hand-over to the workers and
// back costs a crossing of the cores each way: an empty run 0.5 us in one placement of this
// project's VM's two vCPUs, 0.13 us in the other; a pass's first loop, bands and last loop in
// three runs took two more a pass): before(t, begin, end) over each thread's particles (those
// of its stretch) ahead of the bands, each particle's own values only (the pass's first
// loop: its factors, its sums set to 0); and after(t, begin, end) over the same particles
// once every band is done (its last loop: the sums complete).
template <class Visit, class Before, class After>
void forEachInBands(const CellStencil& cells, Visit&& visit, Before&& before, After&& after) {
    const std::vector<int>& bands = cells.bands();
    const int count = int(bands.size()) - 1;
    const std::unique_ptr<std::atomic<bool>[]> done(new std::atomic<bool>[std::size_t(count)]);
    for (int k = 0; k < count; ++k)
        done[std::size_t(k)].store(false, std::memory_order_relaxed);
    // (run out of line, the pass's body inlined into its loop: inlined at run's three call
    // sites the body would be copied three times; called per particle, its set-up, the
    // pass's pointers and constants, was redone for every particle)
    auto run = [&](int k) __attribute__((noinline)) {
        // (a copy in this frame: the pointers and values the passes capture by value then
        // stay in registers over the band; through the caller's closure they were reloaded
        // for every particle)
        std::decay_t<Visit> body(visit);
        for (int i = bands[std::size_t(k)]; i < bands[std::size_t(k) + 1]; ++i)
            body(i);
        done[std::size_t(k)].store(true, std::memory_order_release);
        wakeSleepers();
    };
    auto waitFor = [&](int k) {
        if (k < count)
            spinUntil([&] { return done[std::size_t(k)].load(std::memory_order_acquire); });
    };
    auto runOdd = [&](int k) { waitFor(k - 1), waitFor(k + 1), run(k); };
    BandBalance& balance = cells.balance();
    const std::vector<double>& workBefore = cells.bandWorkBefore();
    ThreadTeam& team = ThreadTeam::shared();
    team.run([&](int t, int threads) {
        // (the stretch taken before the balance's update at the end, which moves the
        // stretches of the passes after this one)
        const auto [first, end] = cells.stretch(t, threads);
        const ParticleRange own{bands[std::size_t(first)], bands[std::size_t(end)]};
        before(t, own.begin, own.end);
        if (t == 0) balance.prepare(threads);
        team.barrier();
        const auto started = std::chrono::steady_clock::now();
        const int lastEven = end > first && (end - 1) % 2 == 0 ? end - 1 : -1;
        const int lastOdd = first % 2 ? first : -1; // (none in an empty stretch: first == end)
        if (lastEven >= 0) run(lastEven);
        for (int even = first + first % 2; even < end + 4; even += 2) {
            if (even < end && even != lastEven) run(even);
            const int odd = even - 3;
            if (odd >= first && odd < end && odd != lastOdd) runOdd(odd);
        }
        if (lastOdd >= 0 && lastOdd < end) runOdd(lastOdd);
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - started;
        balance.record(t, workBefore[std::size_t(end)] - workBefore[std::size_t(first)],
                       took.count());
        team.barrier();
        after(t, own.begin, own.end);
        if (t == 0) balance.update(threads); // (no other thread asks for a stretch in this run)
    });
}
template <class Visit> void forEachInBands(const CellStencil& cells, Visit&& visit) {
    auto none = [](int, int, int) {};
    forEachInBands(cells, visit, none, none);
}
// A caller's loop over a thread's particles, f(t, begin, end), for a pass to run in its run
// of the team (before or after its own loops); none by default. Called once per thread and
// pass, through a pointer: the passes are not compiled again for each caller's loop.
class OwnLoop {
public:
    OwnLoop() = default;
    template <class F>
    OwnLoop(const F& f) // NOLINT(google-explicit-constructor): a lambda passes as one
        : object_(&f), call_([](const void* o, int t, int begin, int end) {
              (*static_cast<const F*>(o))(t, begin, end);
          }) {}
    void operator()(int t, int begin, int end) const {
        if (call_) call_(object_, t, begin, end);
    }

private:
    const void* object_ = nullptr;
    void (*call_)(const void*, int, int, int) = nullptr;
};

// The particles [begin, end) of [0, n) thread t of 'threads' takes in a per-particle loop:
// those of its stretch of bands (the particles it visits in forEachInBands) when 'cells' was
// built for these n particles, else an equal chunk. Loops between the pair passes so touch
// each particle on the core whose caches the passes left it in (dam break dx 0.02, 2
// threads: 3.37-3.39 -> 3.28-3.29 s against equal chunks; with these loops on one thread
// instead, their start-up cost saved, 3.4 -> 3.95 s: the particles then moved between the
// cores at every step).
inline ParticleRange particleRange(const CellStencil* cells, int n, int t, int threads) {
    if (cells && cells->size() == std::size_t(n) && cells->bands().size() > 1) {
        const auto [first, end] = cells->stretch(t, threads);
        return {cells->bands()[std::size_t(first)], cells->bands()[std::size_t(end)]};
    }
    return {int(long(n) * t / threads), int(long(n) * (t + 1) / threads)};
}
// body(i) for every i in [0, n), each thread over its particleRange.
// The body is copied into each thread's frame (as forEachInBands does): what it captures by
// value, pointers and constants, then stays in registers over the loop, where through the
// caller's closure it was reloaded for every particle (in every branch that reads it).
template <class Body> void forEachParticle(const CellStencil* cells, int n, Body&& body) {
    ThreadTeam::shared().run([&](int t, int threads) {
        const auto [begin, end] = particleRange(cells, n, t, threads);
        std::decay_t<Body> local(body);
        for (int i = begin; i < end; ++i)
            local(i);
    });
}
// The values f(i), i in [0, n), combined: each thread combines those of its particleRange
// from 'identity' on, then the threads' results are combined in thread order.
template <class T, class F, class Combine>
T reduceOverParticles(const CellStencil* cells, int n, T identity, F&& f, Combine&& combine) {
    return reduceOverThreads<T>(
        [&](int t, int threads) {
            const auto [begin, end] = particleRange(cells, n, t, threads);
            std::decay_t<F> local(f); // (as forEachParticle's)
            T value = identity;
            for (int i = begin; i < end; ++i)
                value = combine(value, local(i));
            return value;
        },
        combine);
}

// The weights of a block whose lanes from k on (lanesBefore: before k) are taken: 1 in
// those lanes, 0 in the others, read from a table (one load, where comparing lane indices
// took several operations per block). V: Lanes or FloatLanes.
template <class S, int L> struct LaneWeightTable {
    alignas(64) S weights[3 * L];
    constexpr LaneWeightTable() : weights{} {
        for (int l = L; l < 2 * L; ++l)
            weights[l] = 1;
    }
};
template <class V>
alignas(64) inline constexpr LaneWeightTable<ScalarOf<V>, lanesIn<V>> laneWeightTable{};
template <class V> inline V lanesFrom(int k) { // 0 <= k <= lanesIn<V>
    return loadLanes<V>(laneWeightTable<V>.weights + lanesIn<V> - k);
}
template <class V> inline V lanesBefore(int k) { // 0 <= k <= lanesIn<V>
    return loadLanes<V>(laneWeightTable<V>.weights + 2 * lanesIn<V> - k);
}
// The block from t0 with the candidates [j0, j1) taken.
template <class V> inline V lanesBetween(int t0, int j0, int j1) {
    using S = ScalarOf<V>;
    const V index = splat<V>(S(t0)) + laneIndex<V>();
    return select(index >= splat<V>(S(j0)) && index < splat<V>(S(j1)), splat<V>(1), splat<V>(0));
}

// Visits candidates [j0, j1) in whole blocks, body(b0, 1 in every lane), from j0 on;
// returns where the rest begins (j1: none left). With fewer than lanesIn<V> particles in
// all, each candidate alone: body(b, 1), a scalar.
template <class V, class Body>
[[gnu::always_inline]] inline int forEachWholeBlock(int j0, int j1, int n, Body& body) {
    constexpr int L = lanesIn<V>;
    if (n < L) {
        for (int b = j0; b < j1; ++b)
            body(b, ScalarOf<V>(1));
        return j1;
    }
    int b0 = j0;
    for (; b0 + L <= j1; b0 += L)
        body(b0, splat<V>(1));
    return b0;
}

// Visits one particle's candidates in blocks of lanesIn<V> consecutive particles (V: Lanes,
// a register's worth of doubles, or FloatLanes, as many floats): body(b0, weight) with weight a V:
// candidates b0 .. b0 + lanesIn<V> - 1, weight 1 in the lanes to take, 0 in the others (a
// run's last candidates are visited as the run's last full block, the part already visited
// weighted 0). With fewer than lanesIn<V> particles in all, body(b, 1): one candidate,
// weight a scalar. The body is a generic lambda; accumulate() adds its values to lane sums
// either way.
// (Always inlined: called as a function, its body's sums go through memory; GCC's
// heuristics left it out of line once the momentum pass grew by a few operations, and
// that pass took 50 % longer.)
template <class V = Lanes, class Body>
[[gnu::always_inline]] inline void forEachCandidateBlock(const CellStencil::Runs& runs, int n,
                                                         Body&& body) {
    constexpr int L = lanesIn<V>;
    for (int r = 0; r < runs.count; ++r) {
        const int j0 = runs.first[r], j1 = runs.last[r];
        const int b0 = forEachWholeBlock<V>(j0, j1, n, body);
        if (b0 == j1) continue;
        if (j1 >= L) {
            body(j1 - L, lanesFrom<V>(b0 - (j1 - L)));
            continue;
        }
        body(0, lanesBetween<V>(0, b0, j1)); // (a run near the start of memory)
    }
}
// The same over the candidates after particle a in memory: the rest of its own run (from
// a + 1) and the runs after it (the runs lie in memory order, a within one of them); a pair
// of candidates is among exactly one of its two particles' later candidates. The body
// writes to the candidates' sums too, so a run's last candidates are visited as a block
// from the first not yet visited, the lanes past the run weighted 0: no block reaches back
// before the run's start (into particles another band may be writing). At the end of
// memory, where such a block would read past the particles, it is the last lanesIn<V>
// instead.
template <class V = Lanes, class Body>
[[gnu::always_inline]] inline void forEachLaterCandidateBlock(const CellStencil::Runs& runs, int a,
                                                              int n, Body&& body) {
    constexpr int L = lanesIn<V>;
    int own = 0;
    while (runs.last[own] <= a)
        ++own;
    if (runs.openEnded) { // (see Runs::openEnded)
        for (int r = own; r < runs.count; ++r)
            for (int b0 = r == own ? a + 1 : runs.first[r]; b0 < runs.last[r]; b0 += L)
                body(b0, splat<V>(1));
        return;
    }
    for (int r = own; r < runs.count; ++r) {
        const int j0 = r == own ? a + 1 : runs.first[r], j1 = runs.last[r];
        const int b0 = forEachWholeBlock<V>(j0, j1, n, body);
        if (b0 >= j1) continue;
        if (b0 + L <= n) {
            body(b0, lanesBefore<V>(j1 - b0));
            continue;
        }
        body(n - L, lanesBetween<V>(n - L, b0, j1));
    }
}
// Whether none of the L particles whose fluidFlags() start at 'flags' is fluid: a block of a
// wall particle's candidates that adds nothing the passes keep. One load and a test, against
// the block's arithmetic: walls are ~30 % of a tank's particles, most in cells of their own.
template <int L> inline bool noFluidAmong(const std::uint8_t* flags) {
    static_assert(L == 1 || L == 2 || L == 4 || L == 8, "a block of 1, 2, 4 or 8 lanes");
    using Word = std::conditional_t<
        L == 1, std::uint8_t,
        std::conditional_t<L == 2, std::uint16_t,
                           std::conditional_t<L == 4, std::uint32_t, std::uint64_t>>>;
    Word word;
    std::memcpy(&word, flags, sizeof word);
    return word == 0;
}
// forEachLaterCandidateBlock, for a wall particle (FromWall) passing over the blocks with no
// fluid particle: their pairs add only to wall particles' sums, which the passes drop.
template <class V, bool FromWall, class Body>
[[gnu::always_inline]] inline void forEachLaterBlockOf(const CellStencil::Runs& runs, int a, int n,
                                                       const std::uint8_t* fluidFlags,
                                                       Body&& body) {
    if constexpr (FromWall)
        forEachLaterCandidateBlock<V>(
            runs, a, n, [&](int b0, auto weight) __attribute__((always_inline)) {
                if (!noFluidAmong<lanesIn<decltype(weight)>>(fluidFlags + b0)) body(b0, weight);
            });
    else
        forEachLaterCandidateBlock<V>(runs, a, n, body);
}
// v added to (subtracted from) the sums at p[0 .. lanes), or at p[0] for a scalar; p of
// v's scalar type.
template <class T> inline void addTo(ScalarOf<T>* p, T v) {
    if constexpr (lanesIn<T> == 1)
        *p += v;
    else
        storeLanes(p, loadLanes<T>(p) + v);
}
template <class T> inline void subtractFrom(ScalarOf<T>* p, T v) {
    if constexpr (lanesIn<T> == 1)
        *p -= v;
    else
        storeLanes(p, loadLanes<T>(p) - v);
}
// The lane-by-lane minimum with the values at p, kept there.
template <class T> inline void keepSmallestAt(ScalarOf<T>* p, T v) {
    if constexpr (lanesIn<T> == 1)
        *p = minLanes(*p, v);
    else
        storeLanes(p, minLanes(loadLanes<T>(p), v));
}
// v added to the lane sums: lane by lane, or a scalar to lane 0.
template <class V, class T> inline void accumulate(V& sum, T v) {
    static_assert(std::is_same_v<ScalarOf<V>, ScalarOf<T>>, "sums of one precision");
    if constexpr (lanesIn<T> == 1)
        sum[0] += v;
    else
        sum += v;
}
// The lane-by-lane minimum, the same way.
template <class V, class T> inline void keepSmallest(V& smallest, T v) {
    if constexpr (lanesIn<T> == 1)
        smallest[0] = minLanes(smallest[0], v);
    else
        smallest = minLanes(smallest, v);
}

} // namespace nami
