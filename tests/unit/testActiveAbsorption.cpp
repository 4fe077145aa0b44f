// ActiveAbsorption on synthetic states: the correction velocity follows -G (eta - target)
// with the piston's gain, its restart state reads back exactly, and a bias of the level
// does not make the paddle creep.
#include "nami/boundaries/ActiveAbsorption.hpp"
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/physics/LinearWaves.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace nami;

namespace {
// Still water, its surface 'raise' above the level 0.5 m, in front of a paddle face at x = 0.
Particles water(double dx, double raise) {
    Particles pa;
    for (double x = 0.5 * dx; x < 1.0; x += dx)
        for (double z = 0.5 * dx; z < 0.5 + raise - 1e-9; z += dx)
            pa.add(x, z, 1000 * dx * dx, 1000, ParticleType::Fluid);
    return pa;
}

class StillTarget : public PaddleMotion {
public:
    double displacement(double) const override { return 0; }
    std::string describe() const override { return "still"; }
    double targetElevation(double) const override { return 0; }
    double period() const override { return 1.6; }
};

ActiveAbsorptionSettings settings(double period) {
    ActiveAbsorptionSettings s;
    s.depth = 0.5, s.stillWaterLevel = 0.5, s.gaugeOffset = 0.1, s.period = period;
    s.driftTime = 10, s.filterTime = 0;
    return s;
}
} // namespace

TEST(ActiveAbsorption, GainIsThePistonTransferFunctionsAndShallowWaterInTheLimit) {
    double G, c;
    absorptionGain(settings(0), G, c);
    EXPECT_NEAR(G, std::sqrt(9.81 / 0.5), 1e-12);
    EXPECT_NEAR(c, std::sqrt(9.81 * 0.5), 1e-12);
    absorptionGain(settings(1.6), G, c);
    const double w = 2 * M_PI / 1.6, k = waveNumber(w, 0.5);
    EXPECT_NEAR(G, w / pistonTransfer(k * 0.5), 1e-12);
    EXPECT_NEAR(c, w / k, 1e-12);
    absorptionGain(settings(200), G, c); // a very long wave: shallow water
    EXPECT_NEAR(G / std::sqrt(9.81 / 0.5), 1.0, 1e-3);
}

TEST(ActiveAbsorption, CorrectionFollowsTheMeasuredExcessAndRestartsExactly) {
    const double dx = 0.02;
    const Particles pa = water(dx, 2 * dx); // surface 0.04 m high, held
    ActiveAbsorption a(settings(1.6), makeKernel("wendlandC2", 2 * dx), 1000, dx);
    double G, c;
    absorptionGain(settings(1.6), G, c);
    StillTarget target;
    const double dt = 1e-3;
    for (int i = 1; i <= 200; ++i) a.update(pa, i * dt, 0.0, target);
    // A level held 0.04 m above the target: the paddle retreats at about G * 0.04 m/s
    // (less the slow running mean, 2 % after 0.2 s of 10 s, and the drift term).
    EXPECT_NEAR(a.velocity(), -G * 0.04, 0.05 * G * 0.04);
    EXPECT_LT(a.displacement(0.2), 0);
    // Restart: the state written and read back continues bit for bit.
    auto d = parseDictionary(a.stateEntries(), "state");
    ActiveAbsorption b(settings(1.6), makeKernel("wendlandC2", 2 * dx), 1000, dx);
    b.restoreState(*d);
    EXPECT_EQ(b.stateEntries(), a.stateEntries());
    for (int i = 201; i <= 250; ++i) a.update(pa, i * dt, 0.0, target), b.update(pa, i * dt, 0.0, target);
    EXPECT_EQ(b.stateEntries(), a.stateEntries());
}

TEST(ActiveAbsorption, AHeldBiasDoesNotMakeThePaddleCreep) {
    // A level b = 2 cm off for 60 s (a sampling bias, set-down). Without the running mean
    // the paddle would settle G b driftTime = 1 m off; with it, the excursion is the
    // response X = -G b t e^{-t/tau}: at most G b tau / e, and gone after a few tau.
    const double dx = 0.02, b = 0.02;
    const Particles pa = water(dx, b);
    ActiveAbsorption a(settings(1.6), makeKernel("wendlandC2", 2 * dx), 1000, dx);
    double G, c;
    absorptionGain(settings(1.6), G, c);
    StillTarget target;
    double worst = 0;
    for (int i = 1; i <= 6000; ++i) {
        a.update(pa, i * 0.01, 0.0, target);
        worst = std::max(worst, std::abs(a.displacement(i * 0.01)));
    }
    const double peak = G * b * 10 / std::exp(1.0);
    EXPECT_NEAR(worst, peak, 0.25 * peak);
    EXPECT_LT(std::abs(a.displacement(60.0)), 0.1 * peak);
}
