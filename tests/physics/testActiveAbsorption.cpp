// Active absorption (issue #9) on tutorials/activeAbsorption: regular waves in a flume
// closed by a fully reflecting wall, at the length where a rigid paddle and the wall make
// a resonator. With absorption on, the standing-wave envelope is stationary over 32
// periods (each gauge's height in 4-period windows stays within 10 % of the envelope's
// mean height), and after the paddle stops the wave leaving it (Goda-Suzuki at the gauge
// pair P1-P2) is under 10 % of the one arriving; with it off, the envelope grows and the
// paddle re-reflects nearly everything.
#include "CaseRunner.hpp"

#include "nami/io/TableReader.hpp"
#include "nami/measurement/ReflectionAnalysis.hpp"
#include "nami/measurement/WaveStatistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

using namespace nami;

namespace {

const double T = 1.2, depth = 0.3, spacing = 0.44; // the tutorial's waves and gauge pair

Table gaugeTable(const std::string& dir) {
    std::ifstream in(dir + "/postProcessing/gauges/0/surfaceElevation.dat");
    return readTable(in, dir + " surfaceElevation.dat");
}

// Mean wave height of column c in windows of 4 periods from t0 to t1.
std::vector<double> envelope(const Table& g, std::size_t c, double t0, double t1) {
    std::vector<double> h;
    for (double a = t0; a + 4 * T <= t1 + 1e-9; a += 4 * T)
        h.push_back(zeroCrossingStatistics(g.columns[0], g.columns[c], a, a + 4 * T).meanHeight);
    return h;
}

double spread(const std::vector<double>& h) {
    const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
    double mean = 0;
    for (double v : h) mean += v / double(h.size());
    return (*hi - *lo) / mean;
}

} // namespace

TEST(ActiveAbsorption, StationaryEnvelopeAndPaddleReflectionBelowTenPercent) {
    const std::string on = test::prepareCase("activeAbsorption", "absorptionOn", {});
    const std::string off = test::prepareCase(
        "activeAbsorption", "absorptionOff", {{"constant/waveProperties", "activeAbsorption", "no"}});
    // The two runs side by side, one core each.
    const std::string bin = NAMI_BIN_DIR;
    const std::string run = "(cd %s && " + bin + "/particleGen > log.particleGen && " + bin +
                            "/waveSPH > log.waveSPH 2>&1)";
    char cmd[2048];
    std::snprintf(cmd, sizeof cmd,
                  ("OMP_NUM_THREADS=1 sh -c '" + run + " & a=$!; " + run + " & b=$!; wait $a && wait $b'")
                      .c_str(),
                  on.c_str(), off.c_str());
    ASSERT_EQ(std::system(cmd), 0) << "see " << on << "/log.waveSPH and " << off << "/log.waveSPH";
    const Table gOn = gaugeTable(on), gOff = gaugeTable(off);
    ASSERT_GT(gOn.columns[0].back(), 62.4);
    ASSERT_GT(gOff.columns[0].back(), 62.4);

    // Envelope: the first reflection is back at the paddle after 2 x 4.425 m / c_g (1.12
    // m/s) = 7.9 s, and the absorber's running mean (driftTime 8 periods) has settled
    // after another 8 periods: 4-period windows from 14.4 s to the stop at 52.8 s.
    ASSERT_EQ(gOn.names[7], "W5");
    std::printf("mean wave height in 4-period windows, 14.4-52.8 s [m]:\n");
    double envelopeMean = 0, worstOn = 0;
    std::size_t n = 0;
    for (std::size_t c = 1; c < gOn.names.size(); ++c)
        for (double h : envelope(gOn, c, 14.4, 52.8)) envelopeMean += h, ++n;
    envelopeMean /= double(n);
    for (std::size_t c = 1; c < gOn.names.size(); ++c) {
        const auto hOn = envelope(gOn, c, 14.4, 52.8), hOff = envelope(gOff, c, 14.4, 52.8);
        std::printf("  %s  on:", gOn.names[c].c_str());
        for (double h : hOn) std::printf(" %.4f", h);
        std::printf("  (spread %.1f %%)\n      off:", 100 * spread(hOn));
        for (double h : hOff) std::printf(" %.4f", h);
        std::printf("  (spread %.1f %%)\n", 100 * spread(hOff));
        const auto [lo, hi] = std::minmax_element(hOn.begin(), hOn.end());
        worstOn = std::max(worstOn, (*hi - *lo) / envelopeMean);
    }
    std::printf("on: largest change of a gauge's height %.1f %% of the envelope's mean %.4f m\n",
                100 * worstOn, envelopeMean);
    EXPECT_LT(worstOn, 0.10);
    // Off: from the first window after the reflection's return, the wall's standing wave
    // builds up (measured: 2.5 times, to ~0.19 m, where breaking at the wall limits it).
    const auto wallOff = envelope(gOff, 7, 9.6, 52.8);
    std::printf("off: wall gauge W5 %.4f m at 9.6-14.4 s, %.4f m at 48-52.8 s\n", wallOff.front(),
                wallOff.back());
    EXPECT_GT(wallOff.back() / wallOff.front(), 1.8) << "off: the resonator should build up";

    // The paddle's reflection: after the stop (ramp-down over 2.4 s from 52.8 s, past P2
    // by 56.5 s) the wave leaving the paddle is its reflection of the one still arriving
    // (the train's ramp-down is back at P1 from 59.8 s). 5 whole periods from 56 s, so
    // that the waves' frequency is one component of the transform, and only it is used.
    auto paddleReflection = [&](const Table& g) {
        const ReflectionResult r = separateIncidentReflected(g.columns[0], g.columns[1], g.columns[2],
                                                             spacing, depth, 56.0, 56.0 + 5 * T,
                                                             0.9 / T, 1.1 / T);
        // Goda-Suzuki's 'incident' is the wave toward the wall: here the one leaving the paddle.
        return std::pair<double, double>{r.incidentHeight / r.reflectedHeight, r.reflectedHeight};
    };
    const auto [kOn, arrivingOn] = paddleReflection(gOn);
    const auto [kOff, arrivingOff] = paddleReflection(gOff);
    std::printf("paddle reflection (Goda-Suzuki, P1-P2, 56-62 s): on %.1f %% of H_m0 %.4f m "
                "arriving, off %.1f %% of %.4f m\n",
                100 * kOn, arrivingOn, 100 * kOff, arrivingOff);
    EXPECT_LT(kOn, 0.10);
    EXPECT_GT(kOff, 0.5);
}
