// ActiveAbsorption on synthetic states: the correction velocity follows -G (eta - target)
// with the piston's gain, its restart state reads back exactly, and a bias of the level
// does not make the paddle creep; in a closed loop with linear waves its own reflection per
// frequency is the linear theory of absorberReflection.
#include "nami/boundaries/ActiveAbsorption.hpp"
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/physics/LinearWaves.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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

// Restart: a's state read into a fresh absorber, then both updated over steps from..to of
// 0.01 s with 'water': their states agree bit for bit.
void expectRestartIsExact(ActiveAbsorption& a, const ActiveAbsorptionSettings& s, double dx,
                          const Particles& water, int from, int to) {
    auto d = parseDictionary(a.stateEntries(), "state");
    ActiveAbsorption r(s, makeKernel("wendlandC2", 2 * dx), 1000, dx);
    r.restoreState(*d);
    StillTarget target;
    for (int i = from; i <= to; ++i)
        a.update(water, i * 0.01, 0.0, target), r.update(water, i * 0.01, 0.0, target);
    EXPECT_EQ(r.stateEntries(), a.stateEntries());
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
    for (int i = 1; i <= 200; ++i)
        a.update(pa, i * dt, 0.0, target);
    // A level held 0.04 m above the target: the paddle retreats at about G * 0.04 m/s
    // (less the slow running mean, 2 % after 0.2 s of 10 s, and the drift term).
    EXPECT_NEAR(a.velocity(), -G * 0.04, 0.05 * G * 0.04);
    EXPECT_LT(a.displacement(0.2), 0);
    // Restart: the state written and read back continues bit for bit.
    auto d = parseDictionary(a.stateEntries(), "state");
    ActiveAbsorption b(settings(1.6), makeKernel("wendlandC2", 2 * dx), 1000, dx);
    b.restoreState(*d);
    EXPECT_EQ(b.stateEntries(), a.stateEntries());
    for (int i = 201; i <= 250; ++i)
        a.update(pa, i * dt, 0.0, target), b.update(pa, i * dt, 0.0, target);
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

TEST(ActiveAbsorption, OverAWindowABiasMovesThePaddleOnlyForOnePeriod) {
    // Regular waves: the mean taken out over the last period. A level that rises by b = 2
    // cm (held after) moves the paddle while the window's mean catches up with it, one
    // period: X = -G b T / 2 (less the drift term's share), not the running mean's
    // G b driftTime / e (5.8 times more here); then the drift term takes it back.
    const double dx = 0.02, b = 0.02, T = 1.6;
    ActiveAbsorptionSettings s = settings(T);
    s.meanWindow = T;
    const Particles still = water(dx, 0), raised = water(dx, b);
    ActiveAbsorption a(s, makeKernel("wendlandC2", 2 * dx), 1000, dx);
    double G, c;
    absorptionGain(s, G, c);
    StillTarget target;
    double worst = 0;
    for (int i = 1; i <= 6000; ++i) {
        const double t = i * 0.01;
        a.update(t < 5 ? still : raised, t, 0.0, target);
        if (t < 5) {
            ASSERT_LT(std::abs(a.displacement(t)), 1e-3) << "before the rise, t " << t;
        }
        worst = std::max(worst, std::abs(a.displacement(t)));
    }
    const double peak = G * b * T / 2;
    EXPECT_GT(worst, 0.85 * peak);
    EXPECT_LT(worst, 1.02 * peak);
    EXPECT_LT(std::abs(a.displacement(60.0)), 0.05 * peak);
    // Restart: the window's state reads back and continues bit for bit.
    expectRestartIsExact(a, s, dx, raised, 6001, 6100);
}

namespace {
// The absorber in a closed loop with linear waves at one frequency, the real update() in
// it: a wave a cos(omega t) comes in (ramped over 2 periods); the face sends out what
// comes in plus what the correction velocity U generates, eta+ = eta- + U m1(kh)/omega;
// the gauge d in front of the face sees eta+ d/c(omega) later and eta- d/c(omega) earlier
// (a block of water whose surface stands at the sum, shifted as a whole; the delay rounded
// to whole steps of T / steps). Returns the reflected amplitude over the incoming one over
// the last 4 periods of 'periods'.
double loopReflection(const ActiveAbsorptionSettings& s, double omega, int periods,
                      int steps = 400) {
    const double dx = 0.02, a = 0.02, T = 2 * M_PI / omega, dt = T / steps;
    const double k = waveNumber(omega, s.depth), c = omega / k,
                 transfer = pistonTransfer(k * s.depth) / omega;
    Particles block; // 0.3 m wide, its top row dx/2 below the still level 0.5 m
    for (double x = 0.5 * dx; x < 0.3; x += dx)
        for (double z = 0.5 * dx; z < 0.5; z += dx)
            block.add(x, z, 1000 * dx * dx, 1000, ParticleType::Fluid);
    const std::vector<double> z0 = block.z;
    ActiveAbsorption absorber(s, makeKernel("wendlandC2", 2 * dx), 1000, dx);
    StillTarget target;
    auto incoming = [&](double t) {
        return t <= 0 ? 0.0 : a * std::min(1.0, t / (2 * T)) * std::cos(omega * t);
    };
    std::vector<double> out; // eta+ at the face, every dt
    const int n = periods * steps, lag = int(std::lround(s.gaugeOffset / c / dt));
    double sc = 0, ss = 0;
    for (int i = 0; i <= n; ++i) {
        const double t = i * dt;
        out.push_back(incoming(t) + absorber.velocity() * transfer);
        const double eta =
            (i >= lag ? out[std::size_t(i - lag)] : 0.0) + incoming(t + s.gaugeOffset / c);
        for (std::size_t j = 0; j < block.size(); ++j)
            block.z[j] = z0[j] + eta;
        absorber.update(block, t, 0.0, target);
        if (i > n - 4 * steps)
            sc += out.back() * std::cos(omega * t), ss += out.back() * std::sin(omega * t);
    }
    return 2 * std::hypot(sc, ss) / (4 * steps) / a;
}
} // namespace

TEST(ActiveAbsorption, OwnReflectionInALinearLoopIsTheLinearTheorys) {
    // The tutorials' settings (gauge a kernel radius + dx/2 in front, the filter half the
    // gauge-to-face time, tuned to T = 1.6 s in 0.5 m: kh 1.02), the running mean made slow
    // (its 1/(omega driftTime) phase is not in the theory).
    ActiveAbsorptionSettings s = settings(1.6);
    s.gaugeOffset = 0.09, s.driftTime = 1e4;
    double G, c;
    absorptionGain(s, G, c);
    s.filterTime = 0.5 * s.gaugeOffset / c;
    const double w = 2 * M_PI / 1.6;
    // Nearly nothing at the tuning frequency (the low-pass is only nearly a delay there).
    EXPECT_LT(absorberReflection(s, w), 0.005);
    for (double f : {0.5, 1.0, 1.5, 2.0}) {
        const double theory = absorberReflection(s, f * w), loop = loopReflection(s, f * w, 16);
        std::printf("f / f_tuned %.1f: reflection %.4f in the loop, %.4f by linear theory\n", f,
                    loop, theory);
        EXPECT_NEAR(loop, theory, 0.01 + 0.1 * theory) << "f / f_tuned " << f;
    }
    // Away from the tuning it grows: the second harmonic's (slower) waves come back.
    EXPECT_GT(absorberReflection(s, 2 * w), 0.05);
    EXPECT_LT(absorberReflection(s, 1.5 * w), absorberReflection(s, 2 * w));
}

namespace {
// The seawall tutorials' regular-wave settings as read at dx 0.02 (gauge a kernel radius +
// dx/2 = 0.09 m in front, the filter half the gauge-to-face time, drift time 8 periods,
// the mean over one period), tuned to T = 1.6 s in 0.5 m.
ActiveAbsorptionSettings seawallTutorialSettings() {
    ActiveAbsorptionSettings s = settings(1.6);
    s.gaugeOffset = 0.09, s.driftTime = 12.8, s.meanWindow = 1.6;
    double G, c;
    absorptionGain(s, G, c);
    s.filterTime = 0.5 * s.gaugeOffset / c;
    return s;
}
} // namespace

TEST(ActiveAbsorption, OverAWindowItsReflectionIsStillTheLinearTheorys) {
    // The tutorials' regular-wave settings as read: the mean over one period taken out and
    // the drift term at 8 periods, both in the theory. At the waves' frequency and its
    // harmonics the window takes nothing, so it reflects less there than the running mean
    // over the drift time (whose phase adds to the drift term's); between them (1.5 f) it
    // takes something, and the theory says how much.
    ActiveAbsorptionSettings s = seawallTutorialSettings();
    ActiveAbsorptionSettings running = s;
    running.meanWindow = 0;
    const double w = 2 * M_PI / 1.6;
    for (double f : {1.0, 2.0}) {
        std::printf("f / f_tuned %.1f: window %.4f, running mean %.4f by linear theory\n", f,
                    absorberReflection(s, f * w), absorberReflection(running, f * w));
        EXPECT_LT(absorberReflection(s, f * w), absorberReflection(running, f * w));
    }
    for (double f : {1.0, 1.5, 2.0}) {
        const double theory = absorberReflection(s, f * w), loop = loopReflection(s, f * w, 16);
        std::printf(
            "window, f / f_tuned %.1f: reflection %.4f in the loop, %.4f by linear theory\n", f,
            loop, theory);
        EXPECT_NEAR(loop, theory, 0.01 + 0.1 * theory) << "f / f_tuned " << f;
    }
}

TEST(ActiveAbsorption,
     ItsHarmonicsCorrectedReflectNothingInTheLoopAndBetweenThemWhatTheTheorySays) {
    // The tutorials' regular-wave settings at dx 0.02 (gauge 0.09 m, T = 1.6 s in 0.5 m):
    // without the harmonics' correction the 2nd and 3rd harmonics come back 12 % and 64 %.
    ActiveAbsorptionSettings s = seawallTutorialSettings();
    ActiveAbsorptionSettings corrected = s;
    corrected.harmonics = 3, corrected.harmonicPeriod = 1.6;
    const double w = 2 * M_PI / 1.6;
    EXPECT_GT(absorberReflection(s, 3 * w), 0.5);
    for (double f : {1.0, 2.0, 3.0}) {
        // 16 of the waves' periods: the third harmonic's correction settles over ~2 T (its
        // window's estimate feeds back through its own outgoing wave); 1,600 steps a period
        // at 3 f keep the delay's rounding (2 % with 400) out of it.
        const double loop = loopReflection(corrected, f * w, 16 * int(f), 1600 * int(f) / 3);
        std::printf("harmonics corrected, f / f_tuned %.1f: reflection %.4f in the loop "
                    "(uncorrected %.4f by linear theory)\n",
                    f, loop, absorberReflection(s, f * w));
        EXPECT_LT(loop, 0.01) << "f / f_tuned " << f;
    }
    // Between the harmonics each correction's window passes part of it (its sidelobes).
    for (double f : {0.5, 1.5, 2.5}) {
        const double theory = absorberReflection(corrected, f * w),
                     loop = loopReflection(corrected, f * w, 16);
        std::printf("harmonics corrected, f / f_tuned %.1f: reflection %.4f in the loop, %.4f "
                    "by linear theory\n",
                    f, loop, theory);
        EXPECT_NEAR(loop, theory, 0.01 + 0.1 * theory) << "f / f_tuned " << f;
    }
}

TEST(ActiveAbsorption, HarmonicsAreReadForRegularWavesAndRestartExactly) {
    ActiveAbsorptionSettings s = settings(1.6);
    auto plain = parseDictionary("activeAbsorption yes;", "waveProperties");
    ASSERT_TRUE(readActiveAbsorption(*plain, 0.09, 1.6, true, s));
    EXPECT_EQ(s.harmonics, 0); // off unless asked for
    auto asked = parseDictionary("activeAbsorption { harmonics 3; }", "waveProperties");
    ASSERT_TRUE(readActiveAbsorption(*asked, 0.09, 1.6, true, s));
    EXPECT_EQ(s.harmonics, 3);
    EXPECT_DOUBLE_EQ(s.harmonicPeriod, 1.6);
    // A level that moves at the second harmonic, then a restart half-way through a window:
    // the harmonics' windows read back and go on bit for bit.
    const double dx = 0.02;
    StillTarget target;
    ActiveAbsorption a(s, makeKernel("wendlandC2", 2 * dx), 1000, dx);
    const Particles still = water(dx, 0), raised = water(dx, dx);
    for (int i = 1; i <= 500; ++i)
        a.update(std::sin(2 * M_PI * 2 * i * 0.01 / 1.6) > 0 ? raised : still, i * 0.01, 0.0,
                 target);
    EXPECT_NE(a.stateEntries().find("harmonic3Sin"), std::string::npos);
    EXPECT_NE(a.velocity(), 0.0);
    expectRestartIsExact(a, s, dx, raised, 501, 600);
}
