// WindowMean: the mean over the last window from samples at irregular times is the
// window's exact integral over its length: nothing for a sinusoid of the window's period
// or its harmonics, whatever the phase and the steps; a held level exactly; a step in the
// level ramps in over one window; the restart state continues bit for bit.
#include "nami/boundaries/WindowMean.hpp"
#include "nami/core/InputError.hpp"
#include "nami/dictionary/DictionaryReader.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace nami;

namespace {
// Irregular steps of 0.7-1.3 ms, as an adaptive time step makes them.
double step(int i) {
    return 1e-3 * (1 + 0.3 * std::sin(0.37 * i));
}
} // namespace

TEST(WindowMean, TakesNothingOfTheWindowsPeriodAndItsHarmonics) {
    const double T = 1.6, b = 0.003;
    WindowMean m(T, 64);
    double t = 0, worst = 0;
    for (int i = 0; t < 20 * T; ++i, t += step(i)) {
        const double v = b + 0.1 * std::cos(2 * M_PI * t / T + 0.4) +
                         0.03 * std::sin(4 * M_PI * t / T) + 0.01 * std::cos(6 * M_PI * t / T);
        const double mean = m.add(t, v);
        if (t > 2 * T) worst = std::max(worst, std::abs(mean - b));
    }
    // The trapezoids' error only (steps of ~1 ms against a period of 1.6 s / 3).
    EXPECT_LT(worst, 1e-6);
}

TEST(WindowMean, HoldsALevelAndRampsAStepInOverOneWindow) {
    const double T = 1.6, b = 0.02;
    WindowMean m(T, 64);
    double t = 0;
    for (int i = 0; t < 3 * T; ++i, t += step(i))
        m.add(t, 0.0);
    EXPECT_EQ(m.mean(), 0.0);
    const double t1 = t;
    for (int i = 0; t < t1 + 0.5 * T; ++i, t += step(i))
        m.add(t, b);
    // Half a window in: half the step (within a bin of the window, 1/64).
    EXPECT_NEAR(m.mean(), 0.5 * b, b / 64 + 1e-9);
    for (int i = 0; t < t1 + 1.1 * T; ++i, t += step(i))
        m.add(t, b);
    EXPECT_NEAR(m.mean(), b, 1e-12);
}

TEST(WindowMean, RestartsBitForBit) {
    const double T = 1.6;
    WindowMean a(T, 64);
    double t = 0;
    int i = 0;
    for (; t < 2.3 * T; ++i, t += step(i))
        a.add(t, std::sin(t) + 0.1 * std::cos(7 * t));
    auto d = parseDictionary(a.stateEntry("windowMean"), "state");
    WindowMean b(T, 64);
    b.restoreState(*d, "windowMean");
    EXPECT_EQ(b.stateEntry("windowMean"), a.stateEntry("windowMean"));
    for (int k = 0; k < 3000; ++k, ++i, t += step(i)) {
        const double v = std::sin(t) + 0.1 * std::cos(7 * t);
        ASSERT_EQ(a.add(t, v), b.add(t, v)) << "sample " << k;
    }
    // A state that is not one is refused, naming the keyword.
    auto bad = parseDictionary("windowMean (1 2 3);", "state");
    EXPECT_THROW(b.restoreState(*bad, "windowMean"), InputError);
}
