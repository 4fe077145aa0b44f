// fitWavemaker's algorithm against a model flume whose response is linear piston theory
// with a 10 % weaker transfer and a 0.04 s lag (what a coarse SPH flume does to waves,
// roughly): the first guess misses by about that, and each correction multiplies the miss
// by |1 - 0.9 e^{-i omega 0.04}| = 0.21-0.24 (at the group's frequencies, 4.8-5.7 rad/s)
// down to a floor of about 1.5 % (what the tapered record holds outside the paddle's band,
// 0.45-1.8 Hz, which no correction touches): the first correction must cut the miss by 3
// or more, three must bring it under 2 % and the mean height within 1 %.
#include "nami/boundaries/WavemakerFit.hpp"
#include "nami/physics/PistonSpectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace nami;

namespace {
// The model flume: the gauge record the paddle signal makes.
TimeRecord modelFlume(const PaddleSignal& p, const WavemakerFitSettings& s) {
    const double dt = p.t[1] - p.t[0];
    const std::vector<double> eta = pistonElevation(p.X, dt, s.depth, s.distance, FrequencyBand{});
    TimeRecord r;
    for (std::size_t i = 0; i < p.t.size(); ++i) // lag: 2 samples
        r.t.push_back(p.t[i]), r.y.push_back(i < 2 ? 0.0 : 0.9 * eta[i - 2]);
    return r;
}
} // namespace

TEST(WavemakerFit, CorrectionsConvergeOnAModelFlume) {
    WavemakerFitSettings s;
    s.depth = 0.3, s.distance = 1.0, s.band = {0.45, 1.8}, s.taper = 2.2;
    TimeRecord target;
    for (int i = 0; i <= 1200; ++i) { // a bichromatic group, T 1.1 and 1.3 s
        const double t = 0.02 * i, r = t < 1 ? 0 : (t > 4 ? 1 : 0.5 * (1 - std::cos(M_PI * (t - 1) / 3)));
        target.t.push_back(t);
        target.y.push_back(r * 0.02 * (std::cos(2 * M_PI * (t - 1) / 1.1) + std::cos(2 * M_PI * (t - 1) / 1.3)));
    }
    PaddleSignal p = firstGuessPaddle(target, s);
    ASSERT_EQ(p.t.size(), target.t.size());
    EXPECT_EQ(p.X.front(), 0.0); // the paddle starts from rest
    double previous = 1e300;
    for (int k = 0; k <= 3; ++k) {
        const TimeRecord got = modelFlume(p, s);
        const RecordMismatch m = compareRecords(target, got, 4.0, 21.8);
        std::printf("model flume, run %d: RMS/std %.2f %%, height error %+.2f %%\n", k + 1,
                    100 * m.rmsOverStd, 100 * m.heightError());
        if (k == 0) {
            EXPECT_GT(m.rmsOverStd, 0.1);
        }
        if (k == 1) {
            EXPECT_LT(m.rmsOverStd, previous / 3);
        }
        EXPECT_LT(m.rmsOverStd, previous);
        previous = m.rmsOverStd;
        if (k == 3) {
            EXPECT_LT(m.rmsOverStd, 0.02);
            EXPECT_LT(std::abs(m.heightError()), 0.01);
        }
        p = correctedPaddle(p, target, got, s);
    }
}

TEST(WavemakerFit, ComparisonOfARecordWithItselfAndWithAShiftedCopy) {
    TimeRecord a;
    for (int i = 0; i <= 2000; ++i) a.t.push_back(0.01 * i), a.y.push_back(0.05 * std::sin(2 * M_PI * 0.01 * i));
    const RecordMismatch same = compareRecords(a, a, 2, 18);
    EXPECT_LT(same.rmsOverStd, 1e-12);
    EXPECT_NEAR(same.targetMeanHeight, 0.1, 1e-4);
    TimeRecord b = a;
    for (double& y : b.y) y *= 1.1;
    const RecordMismatch more = compareRecords(a, b, 2, 18);
    EXPECT_NEAR(more.rmsOverStd, 0.1, 1e-3); // 10 % more everywhere: RMS/std = 0.1
    EXPECT_NEAR(more.heightError(), 0.1, 1e-3);
}

// A 0.2 mm ripple on a bichromatic group adds zero crossings where the group's waves are
// small (its nodes); the comparison takes the computed height of each of the target's waves,
// so the mean height is off by no more than the ripple's own range (< 2 %), where a count of
// the computed record's own crossings would split waves and pull the mean down.
TEST(WavemakerFit, ARippleAtAGroupsNodeDoesNotSplitAWave) {
    TimeRecord target, computed;
    for (int i = 0; i <= 3000; ++i) {
        const double t = 0.01 * i;
        const double eta = 0.02 * (std::sin(2 * M_PI * t / 1.1) + std::sin(2 * M_PI * t / 1.3));
        target.t.push_back(t), target.y.push_back(eta);
        computed.t.push_back(t), computed.y.push_back(eta + 0.0002 * std::sin(2 * M_PI * 8 * t));
    }
    const RecordMismatch m = compareRecords(target, computed, 2, 28);
    std::printf("group with a ripple: %d target waves, %d computed crossings-waves, height error "
                "%+.2f %%\n", m.targetWaves, m.computedWaves, 100 * m.heightError());
    EXPECT_GT(m.computedWaves, m.targetWaves) << "the ripple added no crossing: the test shows nothing";
    EXPECT_LT(std::abs(m.heightError()), 0.02);
}
