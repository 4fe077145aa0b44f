// VolumeCompensation: the paddle's drift makes good exactly the removed volume over the
// depth (continuity for a piston spanning the depth), follows a steady removal rate q at
// q / h (a long flume's mean current), never overshoots a step (critical damping), and its
// restart state reads back exactly.
#include "nami/boundaries/VolumeCompensation.hpp"
#include "nami/dictionary/DictionaryReader.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace nami;

namespace {
VolumeCompensationSettings settings() {
    VolumeCompensationSettings s;
    s.depth = 0.5, s.responseTime = 1.6;
    return s;
}
} // namespace

TEST(VolumeCompensation, StepOfVolumeEndsAtVolumeOverDepthWithoutOvershoot) {
    VolumeCompensation c(settings());
    const double dt = 1e-3;
    c.advance(0);
    c.addVolume(0.01); // 25 particles of dx 0.02 m
    double t = 0, peak = 0;
    for (int k = 0; k < 30000; ++k) { // 30 s = 19 response times
        t += dt;
        c.advance(t);
        peak = std::max(peak, c.displacement(t));
        EXPECT_GE(c.velocity(), 0);
    }
    EXPECT_NEAR(c.displacement(t), 0.01 / 0.5, 1e-8); // left: (1 + t/tau) e^(-t/tau) = 1.4e-7
    EXPECT_LE(peak, 0.02 + 1e-12);
    // The closed form against the follower's equation at its start: x(t) = D (1 - (1 + t/tau) e^(-t/tau)).
    VolumeCompensation d(settings());
    d.advance(0), d.addVolume(0.01);
    d.advance(1.6);
    EXPECT_NEAR(d.displacement(1.6), 0.02 * (1 - 2 * std::exp(-1.0)), 1e-15);
    EXPECT_NEAR(d.velocity(), 0.02 / 1.6 * std::exp(-1.0), 1e-15);
}

TEST(VolumeCompensation, SteadyRemovalRateGivesTheMeanCurrentQOverH) {
    VolumeCompensation c(settings());
    const double q = 4e-3, dt = 1e-3, dV = 4e-4; // one dx 0.02 particle every 0.1 s
    double t = 0, removed = 0;
    c.advance(0);
    for (int k = 1; k <= 60000; ++k) {
        t = k * dt;
        c.advance(t);
        if (k % 100 == 0) c.addVolume(dV), removed += dV;
    }
    EXPECT_NEAR(removed, q * 60, 1e-9);
    EXPECT_NEAR(c.velocity(), q / 0.5, 0.02 * q / 0.5);
    // A ramp is followed with the lag of a critically damped system, 2 tau, behind the
    // staircase's mid-line (the last step, just added, half a step above it).
    EXPECT_NEAR(c.displacement(t), (removed - 0.5 * dV - q * 2 * 1.6) / 0.5, 0.1 * dV / 0.5);
}

TEST(VolumeCompensation, RestartStateReadsBackExactlyAndBadEntriesAreRefused) {
    VolumeCompensation a(settings());
    a.advance(0);
    a.addVolume(0.0123);
    a.advance(0.37);
    auto d = parseDictionary(a.stateEntries(), "state");
    VolumeCompensation b(settings());
    b.restoreState(*d);
    a.addVolume(0.002), b.addVolume(0.002);
    a.advance(0.9), b.advance(0.9);
    EXPECT_EQ(a.displacement(0.95), b.displacement(0.95));
    EXPECT_EQ(a.velocity(), b.velocity());
    EXPECT_EQ(a.acceleration(), b.acceleration());
    auto bad = parseDictionary("time 0; displacement 0; velocity 0; volume -1;", "state");
    EXPECT_THROW(b.restoreState(*bad), std::exception);
    auto wrong = parseDictionary("time 0; displacement 0; velocity 0; volumes 1;", "state");
    EXPECT_THROW(b.restoreState(*wrong), std::exception);
}

TEST(VolumeCompensation, ReadFromTheWavemakerDictionary) {
    VolumeCompensationSettings s = settings();
    auto off = parseDictionary("type regular;", "waveProperties");
    EXPECT_FALSE(readVolumeCompensation(*off, 1.6, s));
    auto no = parseDictionary("volumeCompensation no;", "waveProperties");
    EXPECT_FALSE(readVolumeCompensation(*no, 1.6, s));
    auto yes = parseDictionary("volumeCompensation yes;", "waveProperties");
    EXPECT_TRUE(readVolumeCompensation(*yes, 1.6, s));
    EXPECT_EQ(s.responseTime, 1.6);
    auto tuned = parseDictionary("volumeCompensation { responseTime 3; }", "waveProperties");
    EXPECT_TRUE(readVolumeCompensation(*tuned, 1.6, s));
    EXPECT_EQ(s.responseTime, 3);
    auto typo = parseDictionary("volumeCompensation { responseTme 3; }", "waveProperties");
    EXPECT_THROW(readVolumeCompensation(*typo, 1.6, s), std::exception);
    auto negative = parseDictionary("volumeCompensation { responseTime -3; }", "waveProperties");
    EXPECT_THROW(readVolumeCompensation(*negative, 1.6, s), std::exception);
}
