// BandBalance: the threads' shares follow their measured speeds (a thread twice as fast
// gets twice the work), none falls below its floor, a pass with a thread that had no work
// changes nothing; and the cell stencil's stretches follow the shares.
#include "nami/neighbours/BandBalance.hpp"
#include "nami/neighbours/CellList.hpp"
#include "nami/neighbours/CellStencil.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace nami;

namespace {
// One pass on two threads: each did 'work' units at its speed (units per second).
void pass(BandBalance& b, double work0, double speed0, double work1, double speed1) {
    b.prepare(2);
    b.record(0, work0, work0 / speed0);
    b.record(1, work1, work1 / speed1);
    b.update(2);
}
} // namespace

TEST(BandBalance, SharesFollowTheThreadsSpeeds) {
    BandBalance b;
    EXPECT_DOUBLE_EQ(b.start(1, 2), 0.5); // equal shares before any pass
    EXPECT_DOUBLE_EQ(b.start(2, 3), 2.0 / 3);
    for (int k = 0; k < 100; ++k) { // thread 0 twice as fast as thread 1
        const double s0 = b.start(1, 2);
        pass(b, s0 * 1000, 2e6, (1 - s0) * 1000, 1e6);
    }
    EXPECT_NEAR(b.start(1, 2), 2.0 / 3, 1e-6);
    EXPECT_DOUBLE_EQ(b.start(0, 2), 0.0);
    EXPECT_DOUBLE_EQ(b.start(2, 2), 1.0);
    // A pass in which thread 1 had nothing to do says nothing of its speed.
    const double before = b.start(1, 2);
    pass(b, 1000, 1e6, 0, 1e6);
    EXPECT_DOUBLE_EQ(b.start(1, 2), before);
    // A thread a hundred times slower keeps a quarter of an equal share, so it is still
    // timed (and recovers its share once it runs at speed again).
    for (int k = 0; k < 200; ++k)
        pass(b, 100, 1e8, 100, 1e6);
    EXPECT_NEAR(1 - b.start(1, 2), 0.125, 0.01);
    for (int k = 0; k < 200; ++k)
        pass(b, 100, 1e6, 100, 1e6);
    EXPECT_NEAR(b.start(1, 2), 0.5, 1e-3);
    // Another thread count starts from equal shares again.
    EXPECT_DOUBLE_EQ(b.start(1, 4), 0.25);
}

TEST(BandBalance, StretchesTakeTheShares) {
    const double radius = 0.04;
    std::mt19937 random(7u);
    std::uniform_real_distribution<double> ux(0, 4.0), uz(0, 0.5);
    std::vector<double> x, z;
    std::vector<int> type;
    for (int i = 0; i < 6000; ++i)
        x.push_back(ux(random)), z.push_back(uz(random)), type.push_back(i % 5 == 0);
    CellList cells;
    cells.build(x, z, CellStencil::cellSize(radius));
    std::vector<double> xs, zs;
    std::vector<int> ts;
    for (const int i : cells.sorted())
        xs.push_back(x[std::size_t(i)]), zs.push_back(z[std::size_t(i)]),
            ts.push_back(type[std::size_t(i)]);
    CellStencil stencil;
    stencil.build(xs, zs, ts, radius);
    const std::vector<double>& work = stencil.bandWorkBefore();
    for (int k = 0; k < 100; ++k) // thread 1 three times as fast
        pass(stencil.balance(), 1000, 1e6, 1000, 3e6);
    ASSERT_NEAR(stencil.balance().start(1, 2), 0.25, 1e-6);
    const auto [first, end] = stencil.stretch(0, 2);
    EXPECT_EQ(first, 0);
    EXPECT_LE(std::fabs(work[std::size_t(end)] - 0.25 * work.back()),
              0.5 * (work[std::size_t(end) + 1] - work[std::size_t(end) - 1]))
        << "thread 0's stretch ends at the band boundary nearest a quarter of the work";
    EXPECT_EQ(stencil.stretch(1, 2).first, end);
    EXPECT_EQ(stencil.stretch(1, 2).end, int(stencil.bands().size()) - 1);
}
