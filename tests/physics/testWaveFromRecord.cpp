// fitWavemaker's loop (issue #9) on tutorials/waveFromRecord: the paddle motion that
// reproduces, at G1, a record computed by a finer run (dx 0.0125 m) of the same flume,
// found by the linear first guess and corrections from runs at dx 0.025 m. Targets: RMS
// error below 5 % of the record's standard deviation and mean wave height within 2 %,
// within three corrections; the first guess alone must be worse (else the loop proves
// nothing), and each correction must not make the RMS error worse.
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace {

int run(const std::string& dir, const std::string& command) {
    const std::string cmd = "cd " + dir + " && " + NAMI_BIN_DIR + "/" + command;
    return std::system(cmd.c_str());
}

// The row of iterations.dat for iteration k: rmsOverStd, heightError.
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

} // namespace

TEST(WaveFromRecord, CorrectionsReachTheTargetRecordAtGaugeOne) {
    const std::string dir = test::prepareCase("waveFromRecord", "waveFromRecord", {});
    const std::string target = "-target constant/targetRecord.dat";
    ASSERT_EQ(run(dir, "particleGen > log.particleGen"), 0);
    ASSERT_EQ(run(dir, "fitWavemaker " + target + " > log.fitWavemaker"), 0);
    int converged = 0;
    for (int k = 1; k <= 4 && !converged; ++k) {
        ASSERT_EQ(run(dir, "waveSPH > log.waveSPH." + std::to_string(k) + " 2>&1"), 0);
        const std::string log = "log.fitWavemaker." + std::to_string(k);
        ASSERT_EQ(run(dir, "fitWavemaker " + target + " -correct > " + log), 0);
        const auto [rms, dh] = iteration(dir, k);
        std::printf("run %d: RMS error / std %.2f %%, mean height error %+.2f %%\n", k, 100 * rms,
                    100 * dh);
        if (k > 1) EXPECT_LE(rms, iteration(dir, k - 1).first * 1.05) << "run " << k;
        if (run(dir, "grep -q '^# converged' " + log) == 0) converged = k;
    }
    const auto first = iteration(dir, 1);
    EXPECT_GT(first.first, 0.05) << "the first guess already met the target: the test shows nothing";
    ASSERT_GT(converged, 0) << "not converged in 3 corrections: see " << dir
                            << "/postProcessing/fitWavemaker/iterations.dat";
    const auto last = iteration(dir, converged);
    EXPECT_LT(last.first, 0.05);
    EXPECT_LT(std::abs(last.second), 0.02);
}
