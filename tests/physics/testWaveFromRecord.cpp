// fitWavemaker's loop (issue #9) on tutorials/waveFromRecord: the paddle motion that
// reproduces, at G1, a record computed by a finer run (dx 0.0125 m) of the same flume,
// found by the linear first guess and three corrections from runs at dx 0.025 m (both
// with density diffusion, as the seawall cases that run a fitted paddle).
// Asserted: the first guess misses the record (RMS error over 10 % of its standard
// deviation: else the loop would prove nothing); after the corrections the group's two
// wave components at G1 match the record's within 2 % in amplitude and 3 degrees in phase,
// and the RMS error is below the first guess's.
// Reported, not asserted: the targets, RMS error below 5 % and mean wave height
// within 2 %. One run at this resolution cannot be held to them: the same paddle motion
// with every displacement changed by 1e-6 gives a G1 record 4.2 % RMS away (12.5 % with
// the pure scheme), and what the coarse flume makes below and above the paddle's band
// (the group's long wave, its harmonics, a slow rise of the mean level by 1 mm) differs
// from the finer run's by 5-6 % RMS (tutorials/waveFromRecord/README.md). The components
// are the robust measure of the claim: the two wave trains the paddle must make, each to 2 %.
#include "CaseRunner.hpp"

#include "nami/io/TableReader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace {

int run(const std::string& dir, const std::string& command) {
    const std::string cmd = "cd " + dir + " && " + NAMI_BIN_DIR + "/" + command;
    return std::system(cmd.c_str());
}

// The row of iterations.dat for run k: rmsOverStd, heightError.
std::pair<double, double> iteration(const std::string& dir, int k) {
    std::ifstream in(dir + "/postProcessing/fitWavemaker/iterations.dat");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream w(line);
        int i;
        double rms, ht, hc, dh;
        if (w >> i >> rms >> ht >> hc >> dh && i == k) return {rms, dh};
    }
    return {1e300, 1e300};
}

nami::Table table(const std::string& path) {
    std::ifstream in(path);
    return nami::readTable(in, path);
}

// Complex amplitude of the component at frequency f over from <= t <= to (projection;
// the record is sampled finely and the window holds many periods).
std::complex<double> component(const nami::Table& t, int c, double f, double from, double to) {
    std::complex<double> s = 0;
    int n = 0;
    for (std::size_t i = 0; i < t.rows(); ++i) {
        const double ti = t.columns[0][i];
        if (ti < from || ti > to) continue;
        s += t.columns[c][i] * std::exp(std::complex<double>(0, -2 * M_PI * f * ti));
        ++n;
    }
    return 2.0 * s / double(n);
}

} // namespace

TEST(WaveFromRecord, CorrectionsReproduceTheRecordsWaveGroupAtGaugeOne) {
    const std::string dir = test::prepareCase("waveFromRecord", "waveFromRecord", {});
    const std::string target = "-target constant/targetRecord.dat";
    ASSERT_EQ(run(dir, "particleGen > log.particleGen"), 0);
    ASSERT_EQ(run(dir, "fitWavemaker " + target + " > log.fitWavemaker"), 0);
    const int runs = 4; // the first guess and three corrections
    for (int k = 1; k <= runs; ++k) {
        std::filesystem::remove_all(dir + "/postProcessing/gauges");
        ASSERT_EQ(run(dir, "waveSPH > log.waveSPH." + std::to_string(k) + " 2>&1"), 0);
        // -compare on the last run: the file that made it stays.
        const std::string mode = k < runs ? " -correct" : " -compare";
        ASSERT_EQ(run(dir, "fitWavemaker " + target + mode + " > log.fitWavemaker." + std::to_string(k)), 0);
        const auto [rms, dh] = iteration(dir, k);
        std::printf("run %d: RMS error / std %.1f %%, mean height error %+.1f %%\n", k, 100 * rms,
                    100 * dh);
    }
    const auto first = iteration(dir, 1), last = iteration(dir, runs);
    EXPECT_GT(first.first, 0.10) << "the first guess already met the record: the test shows nothing";
    EXPECT_LT(last.first, first.first);
    std::printf("issue target RMS error / std < 5 %%: %s (%.1f %%)\n",
                last.first < 0.05 ? "met" : "not met at dx 0.025 m", 100 * last.first);
    std::printf("issue target mean height within 2 %%: %s (%+.1f %%; one run's scatter 2 %%)\n",
                std::abs(last.second) < 0.02 ? "met" : "not met", 100 * last.second);

    // The group's components T1 = 1.1 s and T2 = 1.3 s at G1, over the comparison window
    // (after the 2.2 s taper, before the end taper).
    const nami::Table goal = table(dir + "/constant/targetRecord.dat");
    const nami::Table got = table(dir + "/postProcessing/gauges/0/surfaceElevation.dat");
    for (double T : {1.1, 1.3}) {
        const auto a = component(goal, 1, 1 / T, 4.0, 21.8), b = component(got, 1, 1 / T, 4.0, 21.8);
        const double ratio = std::abs(b) / std::abs(a), phase = std::arg(b / a) * 180 / M_PI;
        std::printf("component T = %.1f s: record %.4f m, run %.4f m (%+.1f %%), phase %+.1f deg\n",
                    T, std::abs(a), std::abs(b), 100 * (ratio - 1), phase);
        EXPECT_NEAR(ratio, 1.0, 0.02) << "T " << T;
        EXPECT_LT(std::abs(phase), 3.0) << "T " << T;
    }
}
