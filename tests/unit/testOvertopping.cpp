// Overtopping counter on synthetic particle motion: known crossings counted exactly once,
// including particles that cross back, with the right volume per particle.
#include "nami/measurement/OvertoppingCounter.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace nami;

TEST(OvertoppingCounter, EachCrossingParticleCountedOnceWithItsVolume) {
    const double dx = 0.02, rho0 = 1000, line = 1.0;
    Particles pa;
    for (int i = 0; i < 10; ++i)
        pa.add(0.9, 0.5 + 0.02 * i, rho0 * dx * dx, 1000, ParticleType::Fluid);
    pa.add(1.5, 0.5, rho0 * dx * dx, 1000, ParticleType::Wall); // walls never count
    OvertoppingCounter c(line, rho0);
    EXPECT_EQ(c.update(pa), 0);
    // Particles 0..3 move over the line; 2 and 3 then come back and go over again.
    for (int i = 0; i < 4; ++i)
        pa.x[i] = 1.01;
    EXPECT_EQ(c.update(pa), 4);
    pa.x[2] = pa.x[3] = 0.95;
    EXPECT_EQ(c.update(pa), 0);
    pa.x[2] = pa.x[3] = 1.2;
    pa.x[4] = 1.0; // exactly on the line counts
    EXPECT_EQ(c.update(pa), 1);
    EXPECT_EQ(c.count(), 5);
    EXPECT_DOUBLE_EQ(c.volume(), 5 * dx * dx);
    // A particle that vanished uncounted (removed between snapshots) counts once too.
    EXPECT_EQ(c.countVanished({7, 2}, {rho0 * dx * dx, rho0 * dx * dx}), 1);
    EXPECT_EQ(c.count(), 6);
    EXPECT_NEAR(c.volume(), 6 * dx * dx, 1e-15);
}

TEST(OvertoppingCounter, MeanDischargeFromCumulativeVolume) {
    std::vector<double> t, v;
    for (int k = 0; k <= 100; ++k)
        t.push_back(0.1 * k), v.push_back(k < 20 ? 0.0 : 0.003 * (0.1 * k - 2.0));
    EXPECT_NEAR(meanDischarge(t, v, 2.0, 10.0), 0.003, 1e-12);
    EXPECT_NEAR(meanDischarge(t, v, 0.0, 10.0), 0.003 * 8 / 10, 1e-12);
}

// The summary line: q in three units over its window; a window with no time of the record
// (averageFrom after the run's end) reads so, not NaN (the tables and logs never print one).
TEST(OvertoppingCounter, SummaryGivesTheMeanOrSaysTheWindowIsEmpty) {
    std::vector<double> t, v;
    for (int k = 0; k <= 40; ++k)
        t.push_back(0.1 * k), v.push_back(0.003 * 0.1 * k);
    const std::string line =
        dischargeSummary(meanDischarge(t, v, 1.0, 4.0), 1.0, 4.0, 12, 0.012, 4);
    EXPECT_NE(line.find("mean discharge q over 1-4 s: 0.003 m3/(m s) = 3 l/(s m) = 30 cm3/cm/s"),
              std::string::npos)
        << line;
    EXPECT_NE(line.find("12 particles, 0.012 m3/m overtopped by 4 s"), std::string::npos) << line;
    const double none = meanDischarge(t, v, 10.0, 4.0); // averageFrom 10 s, the run ended at 4 s
    EXPECT_FALSE(std::isfinite(none));
    const std::string empty = dischargeSummary(none, 10.0, 4.0, 0, 0.0, 4);
    EXPECT_EQ(empty.find("nan"), std::string::npos) << empty;
    EXPECT_NE(empty.find("no mean discharge q over 10-4 s: the record holds no stretch"),
              std::string::npos)
        << empty;
}
