// A short coarse verticalSeawall run overtops (q > 0), its particle ledger balances
// exactly (fluid in the domain + overtopped = initial), and countOvertopping, from the
// saved snapshots, agrees with the in-run count at every snapshot. (The run has a splash
// particle taken out past the control line near t = 8.9 s, before the next count: it went
// over the wall, and both counts book it as overtopped.)
#include "CaseRunner.hpp"

#include "nami/io/ParticleVtk.hpp"
#include "nami/io/TableReader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

using namespace nami;

TEST(VerticalSeawall, OvertopsLedgerBalancesPostProcessingAgrees) {
    const std::string dir = test::runTutorial(
        "verticalSeawall", "verticalSeawall_short",
        {{"system/controlDict", "endTime", "11"}, {"system/controlDict", "averageFrom", "7"}});
    std::ifstream in(dir + "/postProcessing/overtopping/0/overtopping.dat");
    const Table run = readTable(in, "overtopping.dat");
    ASSERT_GT(run.rows(), 100u);
    const double volume = run.columns[1].back();
    const long overtopped = long(run.columns[2].back());
    std::printf("verticalSeawall short (dx 0.02, 11 s): %ld particles overtopped, %.5f m3/m\n",
                overtopped, volume);
    EXPECT_GT(overtopped, 0);
    EXPECT_NEAR(volume, overtopped * 0.02 * 0.02, 1e-12); // m / rho0 = dx^2 each

    // Ledger: every fluid particle of 0/ is in the last snapshot or was overtopped.
    const Particles start = readParticlesVtu(dir + "/0/particles.vtu");
    const Particles end = readParticlesVtu(dir + "/11/particles.vtu");
    EXPECT_EQ(start.count(ParticleType::Fluid),
              end.count(ParticleType::Fluid) + std::size_t(overtopped));

    // The post-processing utility over the same snapshots.
    const std::string out = dir + "/countOvertopping.dat";
    const std::string cmd =
        std::string(NAMI_BIN_DIR) + "/countOvertopping -case " + dir + " > " + out;
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream post(out);
    const Table pp = readTable(post, out);
    int compared = 0;
    for (std::size_t r = 0; r < pp.rows(); ++r)
        for (std::size_t k = 0; k < run.rows(); ++k)
            if (std::fabs(run.columns[0][k] - pp.columns[0][r]) < 1e-9) {
                EXPECT_EQ(long(pp.columns[2][r]), long(run.columns[2][k]))
                    << "t " << pp.columns[0][r];
                ++compared;
            }
    EXPECT_GE(compared, 20);
}
