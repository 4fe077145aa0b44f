// Dam break against Martin & Moyce (1952) Table 2 (0.84 <= T <= 3.33): RMS relative front
// error below 15 % unshifted and 5 % with the best |dT| <= 0.5. As dx halves, the
// shape error (best shift) must not grow. The unshifted error is printed but is not
// expected to fall: the coarse run's numerical dissipation slows its front, and the
// inviscid free-slip limit runs ahead of the experiment (gate opening, floor friction;
// ../shared/validation/README.md), so the unshifted error rises toward that limit.
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace nami;

namespace {
Comparison frontErrors(const std::string& dir, double a) {
    const Series front = test::column(dir + "/postProcessing/front/0/front.dat", 1);
    Series z;
    for (std::size_t k = 0; k < front.t.size(); ++k) {
        z.t.push_back(front.t[k] * std::sqrt(2 * 9.81 / a));
        z.y.push_back(front.y[k] / a);
    }
    const Series mm =
        readValidationCsv(validationDataDir() + "/dambreak_martin_moyce_1952_n2_front.csv");
    return compareSeries(z, mm, 0.84, 3.33, 0.5);
}
// Runs a variant of the tutorial and prints its front errors.
Comparison runAndReport(const std::string& label, const std::string& runName,
                        const std::vector<test::Edit>& edits) {
    const Comparison c = frontErrors(test::runTutorial("damBreak", runName, edits), 1.0);
    std::printf("damBreak %s: front RMS error unshifted %.2f %%, best shift dT %+.3f: %.2f %%\n",
                label.c_str(), 100 * c.rmsUnshifted, c.bestShift, 100 * c.rmsShifted);
    return c;
}
} // namespace

TEST(DamBreak, PaperSchemeFrontMatchesMartinMoyceAndConverges) {
    const double a = 1.0;
    double previous = 1e9;
    for (const char* dx : {"0.04", "0.02"}) {
        const std::string dir = test::runTutorial("damBreak", std::string("damBreak_") + dx,
                                                  {{"constant/geometryDict", "dx", dx}});
        const Comparison c = frontErrors(dir, a);
        std::printf("damBreak paper dx %s: front RMS error unshifted %.2f %%, best shift dT %+.3f: "
                    "%.2f %%\n",
                    dx, 100 * c.rmsUnshifted, c.bestShift, 100 * c.rmsShifted);
        EXPECT_EQ(c.rows.size(), 14u); // every Martin & Moyce point in the window was compared
        EXPECT_LT(c.rmsUnshifted, 0.15);
        EXPECT_LT(c.rmsShifted, 0.05);
        EXPECT_LE(c.rmsShifted, previous) << "front shape error grew as dx was halved";
        previous = c.rmsShifted;
    }
}

// The pair passes' single precision (sphSchemes precision single) against double: the fronts
// agree to within one particle spacing (what the front, the farthest fluid particle, is
// resolved to) at every sample, and both meet Martin & Moyce as above.
TEST(DamBreak, SingleAndDoublePrecisionGiveTheSameFront) {
    const double dx = 0.04;
    const std::string single = test::runTutorial(
        "damBreak", "damBreak_single_0.04",
        {{"constant/geometryDict", "dx", "0.04"}, {"system/sphSchemes", "precision", "single"}});
    const std::string exact = test::runTutorial("damBreak", "damBreak_double_0.04",
                                                {{"constant/geometryDict", "dx", "0.04"}});
    const Series a = test::column(single + "/postProcessing/front/0/front.dat", 1);
    const Series b = test::column(exact + "/postProcessing/front/0/front.dat", 1);
    ASSERT_EQ(a.t.size(), b.t.size());
    ASSERT_GT(a.t.size(), 100u);
    double worst = 0;
    for (std::size_t k = 0; k < a.t.size(); ++k) {
        ASSERT_NEAR(a.t[k], b.t[k], 1e-3); // (each the first step past a sample time)
        worst = std::max(worst, std::abs(a.y[k] - b.y[k]));
    }
    std::printf("damBreak dx 0.04: fronts in single and double precision %.4f m apart at worst "
                "(dx %.2f m)\n",
                worst, dx);
    EXPECT_LE(worst, dx);
    for (const std::string& dir : {single, exact}) {
        const Comparison c = frontErrors(dir, 1.0);
        EXPECT_LT(c.rmsUnshifted, 0.15) << dir;
        EXPECT_LT(c.rmsShifted, 0.05) << dir;
    }
}

TEST(DamBreak, StandardSchemeRunsAndIsReported) {
    const Comparison c = runAndReport(
        "standard dx 0.04", "damBreak_standard_0.04",
        {{"constant/geometryDict", "dx", "0.04"}, {"system/sphSchemes", "scheme", "standard"}});
    EXPECT_LT(c.rmsUnshifted, 0.15);
    EXPECT_LT(c.rmsShifted, 0.05);
}

TEST(DamBreak, VerletIntegratorRunsAndMatches) {
    const Comparison c =
        runAndReport("verlet (monaghan, no viscosity) dx 0.04", "damBreak_verlet_0.04",
                     {{"constant/geometryDict", "dx", "0.04"},
                      {"system/sphSchemes", "integrator", "verlet"},
                      {"system/sphSchemes", "momentum", "monaghan"}});
    EXPECT_LT(c.rmsUnshifted, 0.15);
    EXPECT_LT(c.rmsShifted, 0.05);
}
