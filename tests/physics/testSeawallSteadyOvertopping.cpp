// Issue #9: a 60 s verticalSeawall run (the tutorial's settings: regular waves, active
// absorption, volume compensation) holds what sets the overtopping rate steady, at coarse
// resolution (dx 0.025 m, 60 s, ~6 minutes on one core; at dx 0.04 m, 4 particles per
// wave height, the tongue over the crest is a particle thick and, with the walls tight,
// the overtopping stops after 40 s, so the wall reflects more and H at gauge 6 grows 9 %):
// - the flume's water: the fluid left in the domain plus what the paddle's drift has
//   displaced (depth x drift) is the initial volume, to within what the drift's follower
//   still lags behind the removed volume; the paddle's particles have moved by it;
// - its mean level: the mean of all gauges over 40-60 s is within 7 mm of that over
//   10-30 s (without compensation the overtopped volume, ~0.15 m3/m more by then, spread
//   over the ~7 m of flume, lowers it by ~2 cm);
// - the waves: the mean height at gauge 6 over 40-60 s differs from that over 10-30 s by
//   less than 3 standard errors of that difference, from the scatter of the waves' own
//   heights in each window (a steady flume's two means differ by sampling alone; ~12 waves
//   per window, so one run can show no finer steadiness than that).
// Both are single 60 s runs of a chaotic flow: the same case run five times, its
// trajectory perturbed at round-off level (summation order, the neighbour search's skin),
// gave a level change of -3.9, -4.6, -4.7, -5.0, -4.0 mm and a change of H6 of -2.4, -3.0,
// -3.2, -6.6, +8.0 % (2026-12-19). Of the level's fall, ~3 mm is the volume the follower
// still owes at 60 s (0.022 m3/m over the flume); the level's bound was 5 mm, set on one
// run. H6's bound was 5 %, then 8 %, each set on the trajectories seen until then, and the
// fifth fell outside it: the five changes scatter by 5.5 % (standard deviation), as the
// sampling error predicts (the fifth run's standard error of the difference: 1.0 cm, 4.6 %
// of H), so the bound is now that error's, from the run itself, not a number fitted to runs.
// The rate itself (printed: q over 10-35 s and 35-60 s) is ~10 particles per wave at this
// resolution; bench/seawallSteady measures its steadiness at dx 0.02 m.
#include "CaseRunner.hpp"

#include "nami/io/ParticleVtk.hpp"
#include "nami/io/TableReader.hpp"
#include "nami/measurement/OvertoppingCounter.hpp"
#include "nami/measurement/WaveStatistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace nami;

namespace {
Table tableOf(const std::string& path) {
    std::ifstream in(path);
    return readTable(in, path);
}

double meanLevel(const Table& g, double from, double to) {
    double sum = 0;
    long n = 0;
    for (std::size_t r = 0; r < g.rows(); ++r)
        if (g.columns[0][r] >= from && g.columns[0][r] < to)
            for (std::size_t c = 1; c < g.columns.size(); ++c)
                sum += g.columns[c][r], ++n;
    return sum / double(n);
}

double paddleMeanX(const Particles& pa) {
    double sum = 0;
    long n = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.type[i] == int(ParticleType::Paddle)) sum += pa.x[i], ++n;
    return sum / double(n);
}
} // namespace

TEST(VerticalSeawall, SixtySecondsCompensatedFlumeKeepsItsWaterLevelAndWaves) {
    const double dx = 0.025, depth = 0.5, tau = 1.6; // the paddle's depth; response = period
    const std::string dir = test::prepareCase(
        "verticalSeawall", "verticalSeawall_steady",
        {{"constant/geometryDict", "dx", "0.025"}, {"system/controlDict", "endTime", "60"}});
    { // log the paddle's motion as run
        const std::string path = dir + "/system/controlDict";
        std::ifstream in(path);
        std::stringstream ss;
        ss << in.rdbuf();
        std::string text = ss.str();
        const std::size_t at = text.find("functions\n{\n");
        ASSERT_NE(at, std::string::npos);
        text.insert(at + 12, "    paddle { type paddle; interval 0.02; }\n");
        std::ofstream(path) << text;
    }
    nami::generateCase(dir);
    nami::runCase(dir);

    const Table ov = tableOf(dir + "/postProcessing/overtopping/0/overtopping.dat");
    const Table gauges = tableOf(dir + "/postProcessing/gauges/0/surfaceElevation.dat");
    const Table paddle = tableOf(dir + "/postProcessing/paddle/0/paddle.dat");
    ASSERT_EQ(paddle.columns.size(), 5u);
    const Particles start = readParticlesVtu(dir + "/0/particles.vtu");
    const Particles end = readParticlesVtu(dir + "/60/particles.vtu");

    // Water: initial = in the domain + depth x drift, less the follower's lag (the removed
    // volume's last ~6 tau, where its response kernel (s / tau^2) e^(-s/tau) holds 98 %).
    const double removed = ov.columns[1].back();
    const double drift = paddle.columns[4].back();
    const double lagBound = 6 * tau * meanDischarge(ov.columns[0], ov.columns[1], 60 - 6 * tau, 60) +
                            0.02 * removed + dx * dx;
    const double v0 = double(start.count(ParticleType::Fluid)) * dx * dx;
    const double v1 = double(end.count(ParticleType::Fluid)) * dx * dx;
    const double shortfall = v0 - (v1 + depth * drift);
    // The paddle's particles moved by the whole displacement logged (motion + corrections).
    const double moved = paddleMeanX(end) - paddleMeanX(start);

    const double level1 = meanLevel(gauges, 10, 30), level2 = meanLevel(gauges, 40, 60);
    const WaveStatistics h1 = zeroCrossingStatistics(gauges.columns[0], gauges.columns[6], 10, 30);
    const WaveStatistics h2 = zeroCrossingStatistics(gauges.columns[0], gauges.columns[6], 40, 60);
    // Standard error of a window's mean height, from its waves' scatter.
    auto standardError = [](const WaveStatistics& w) {
        const std::size_t n = w.heights.size();
        if (n < 2) return 0.0;
        double s2 = 0;
        for (const double H : w.heights)
            s2 += (H - w.meanHeight) * (H - w.meanHeight);
        return std::sqrt(s2 / double(n - 1) / double(n));
    };
    const double heightError = std::hypot(standardError(h1), standardError(h2));
    const double q1 = meanDischarge(ov.columns[0], ov.columns[1], 10, 35);
    const double q2 = meanDischarge(ov.columns[0], ov.columns[1], 35, 60);
    std::printf("verticalSeawall 60 s, dx 0.025: removed %.4f m3/m, drift %.4f m (shortfall %.5f, "
                "lag bound %.5f m3/m); paddle moved %.4f m, logged %.4f m; mean level %.2f -> "
                "%.2f cm; H6 %.1f -> %.1f cm (%zu and %zu waves, standard error of the change "
                "%.2f cm); q 10-35 s %.2e, 35-60 s %.2e m3/(m s)\n",
                removed, drift, shortfall, lagBound, moved, paddle.columns[1].back(), 100 * level1,
                100 * level2, 100 * h1.meanHeight, 100 * h2.meanHeight, h1.heights.size(),
                h2.heights.size(), 100 * heightError, q1, q2);

    EXPECT_GT(removed, 0.05); // the case overtops: this test measures something
    EXPECT_GE(shortfall, -dx * dx);
    EXPECT_LE(shortfall, lagBound);
    EXPECT_NEAR(moved, paddle.columns[1].back(), 1e-6);
    EXPECT_GT(drift, 0.5 * removed / depth);
    EXPECT_NEAR(level2, level1, 0.007);
    ASSERT_GE(h1.heights.size(), 8u);
    ASSERT_GE(h2.heights.size(), 8u);
    EXPECT_NEAR(h2.meanHeight, h1.meanHeight, 3 * heightError);
}
