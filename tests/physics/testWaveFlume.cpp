// A short coarse flume run: the mean wave height one wavelength from the paddle is within
// 10 % of the target (linear piston theory, Biesel); the in-run gauges and sampleGauges'
// code agree on the saved snapshots to round-off.
#include "CaseRunner.hpp"

#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/io/ParticleVtk.hpp"
#include "nami/io/TableReader.hpp"
#include "nami/measurement/SurfaceGauges.hpp"
#include "nami/measurement/WaveStatistics.hpp"
#include "nami/solver/CaseSettings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace nami;

TEST(WaveFlume, WaveHeightOneWavelengthFromPaddle) {
    const std::string dir = test::runTutorial(
        "waveFlume", "waveFlume_short",
        test::shortWaveFlume({{"system/controlDict", "endTime", "12"},
                              {"system/controlDict", "writeInterval", "0.5"}}));
    std::ifstream in(dir + "/postProcessing/gauges/0/surfaceElevation.dat");
    const Table t = readTable(in, "surfaceElevation.dat");
    ASSERT_EQ(t.names[2], "G1");
    const WaveStatistics s = zeroCrossingStatistics(t.columns[0], t.columns[2], 6.0, 12.0);
    std::printf("waveFlume short, dx 0.025: G1 (1 L from the paddle) %d waves, H mean %.4f m "
                "(target 0.1, %+.1f %%), T mean %.4f s (target 1.6)\n",
                s.waves, s.meanHeight, 100 * (s.meanHeight / 0.1 - 1), s.meanPeriod);
    EXPECT_GE(s.waves, 3);
    EXPECT_NEAR(s.meanHeight, 0.1, 0.01);
    EXPECT_NEAR(s.meanPeriod, 1.6, 0.05);

    // Post-processing with the same code reproduces the in-run samples at the write times.
    const MeasurementContext ctx = readMeasurementContext(dir);
    auto control = readDictionary(dir + "/system/controlDict", "system/controlDict");
    const SurfaceGauges gauges(readGaugeSettings(control->subDict("functions").subDict("gauges"),
                                                 ctx.dx, {"type", "interval"}),
                               makeKernel(ctx.kernel, ctx.h), ctx.rho0);
    int compared = 0;
    for (const auto& td : listTimeDirectories(dir, "particles.vtu")) {
        ParticleFileInfo info;
        const auto eta =
            gauges.measure(readParticlesVtu(dir + "/" + td.name + "/particles.vtu", &info));
        for (std::size_t r = 0; r < t.rows(); ++r)
            if (std::fabs(t.columns[0][r] - info.time) < 1e-9) {
                for (std::size_t g = 0; g < eta.size(); ++g)
                    EXPECT_NEAR(eta[g], t.columns[g + 1][r],
                                1e-9 * std::max(1.0, std::fabs(eta[g])))
                        << "t " << info.time << " gauge " << g;
                ++compared;
            }
    }
    EXPECT_GE(compared, 20);
}
