// The FFT wrapper, the per-frequency piston transfer and the Goda-Suzuki separation on
// synthetic records whose answers are known in closed form.
#include "nami/measurement/ReflectionAnalysis.hpp"
#include "nami/physics/LinearWaves.hpp"
#include "nami/physics/PistonSpectrum.hpp"
#include "nami/physics/Spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace nami;

TEST(Spectrum, RoundTripInDoublePrecision) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise;
    for (std::size_t n : {8u, 9u, 1000u, 4096u}) {
        std::vector<double> y(n);
        for (double& v : y) v = noise(rng);
        const auto s = realSpectrum(y);
        ASSERT_EQ(s.size(), n / 2 + 1);
        double sum = 0;
        for (double v : y) sum += v;
        EXPECT_NEAR(s[0].real(), sum, 1e-9 * double(n)); // component 0 is the sum
        if (n % 2) {
            EXPECT_THROW(inverseRealSpectrum(s, n), std::invalid_argument);
            continue;
        }
        const auto back = inverseRealSpectrum(s, n);
        ASSERT_EQ(back.size(), n);
        double e = 0;
        for (std::size_t i = 0; i < n; ++i) e = std::max(e, std::abs(back[i] - y[i]));
        EXPECT_LT(e, 1e-12) << n; // double precision, normalised inverse
    }
}

TEST(PistonSpectrum, RegularMotionGivesBieselHeightAndPhase) {
    // X = S/2 sin(w t) makes eta = m1 S/2 cos(w t - k d). The motion is ramped in and out
    // over 2 periods (an abrupt start sends short, slow waves that would still be passing
    // d = 2 m at mid-record); compared in the middle, where the ramps' waves have gone.
    const double h = 0.5, T = 1.6, w = 2 * M_PI / T, S = 0.1, dt = 0.01, d = 2.0, ramp = 2 * T;
    const std::size_t n = 3200; // 20 periods
    std::vector<double> X(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = double(i) * dt, edge = std::min(t, double(n - 1) * dt - t);
        const double r = edge < ramp ? 0.5 * (1 - std::cos(M_PI * edge / ramp)) : 1.0;
        X[i] = r * 0.5 * S * std::sin(w * t);
    }
    const double k = waveNumber(w, h), m1 = pistonTransfer(k * h);
    const std::vector<double> eta = pistonElevation(X, dt, h, d, FrequencyBand{});
    double err = 0;
    for (std::size_t i = 1200; i < 2000; ++i) {
        ASSERT_TRUE(std::isfinite(eta[i]));
        err = std::max(err, std::abs(eta[i] - m1 * 0.5 * S * std::cos(w * double(i) * dt - k * d)));
    }
    EXPECT_LT(err, 0.01 * m1 * 0.5 * S);
    // The inverse gives the motion back (within the band).
    const std::vector<double> X2 = pistonDisplacement(eta, dt, h, d, FrequencyBand{0.3, 3});
    err = 0;
    for (std::size_t i = 1200; i < 2000; ++i) err = std::max(err, std::abs(X2[i] - X[i]));
    EXPECT_LT(err, 0.01 * 0.5 * S);
    EXPECT_NEAR(peakFrequency(X, dt), 1 / T, 0.01);
}

TEST(PistonSpectrum, BandRemovesComponentsOutsideIt) {
    const double dt = 0.02;
    std::vector<double> eta(4096);
    for (std::size_t i = 0; i < eta.size(); ++i) {
        const double t = double(i) * dt;
        eta[i] = 0.02 * std::cos(2 * M_PI * 0.6 * t) + 0.02 * std::cos(2 * M_PI * 4.0 * t);
    }
    const auto X = pistonDisplacement(eta, dt, 0.5, 0.0, FrequencyBand{0.3, 1.5});
    const auto back = pistonElevation(X, dt, 0.5, 0.0, FrequencyBand{});
    double err = 0;
    for (std::size_t i = 1000; i < 3000; ++i) {
        ASSERT_TRUE(std::isfinite(back[i])); // (a NaN would pass the max below)
        err = std::max(err, std::abs(back[i] - 0.02 * std::cos(2 * M_PI * 0.6 * double(i) * dt)));
    }
    EXPECT_LT(err, 0.002); // the 4 Hz part is gone, the 0.6 Hz part kept
}

TEST(ReflectionAnalysis, GodaSuzukiSeparatesKnownWaves) {
    // Incident a_I cos(w t - k x) and reflected a_R cos(w t + k x + phi): every record
    // length, spacing and phase gives back the amplitudes (components of a random sea too).
    const double h = 0.3, g = 9.81, dt = 0.02;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 2 * M_PI);
    struct Comp { double f, aI, aR, pI, pR; };
    std::vector<Comp> comps;
    double vI = 0, vR = 0;
    for (double f = 0.6; f <= 1.2; f += 0.05) {
        comps.push_back({f, 0.01, 0.004, u(rng), u(rng)});
        vI += 0.5 * 0.01 * 0.01, vR += 0.5 * 0.004 * 0.004;
    }
    const double x1 = 1.0, spacing = 0.35;
    std::vector<double> t, e1, e2;
    for (int i = 0; i <= 12000; ++i) {
        const double ti = i * dt;
        double a = 0, b = 0;
        for (const Comp& c : comps) {
            const double w = 2 * M_PI * c.f, k = waveNumber(w, h, g);
            a += c.aI * std::cos(w * ti - k * x1 + c.pI) + c.aR * std::cos(w * ti + k * x1 + c.pR);
            b += c.aI * std::cos(w * ti - k * (x1 + spacing) + c.pI) +
                 c.aR * std::cos(w * ti + k * (x1 + spacing) + c.pR);
        }
        t.push_back(ti), e1.push_back(a), e2.push_back(b);
    }
    const ReflectionResult r = separateIncidentReflected(t, e1, e2, spacing, h, 0, 240);
    EXPECT_NEAR(r.incidentHeight, 4 * std::sqrt(vI), 0.03 * 4 * std::sqrt(vI));
    EXPECT_NEAR(r.reflectedHeight, 4 * std::sqrt(vR), 0.05 * 4 * std::sqrt(vR));
    EXPECT_NEAR(r.coefficient, 0.4, 0.02);
    // A pure standing wave (full reflection) reads K = 1; a progressive one K = 0.
    std::vector<double> s1, s2, p1, p2;
    const double w = 2 * M_PI / 1.2, k = waveNumber(w, h, g);
    for (double ti : t) {
        s1.push_back(0.02 * std::cos(k * x1) * std::cos(w * ti));
        s2.push_back(0.02 * std::cos(k * (x1 + spacing)) * std::cos(w * ti));
        p1.push_back(0.02 * std::cos(w * ti - k * x1));
        p2.push_back(0.02 * std::cos(w * ti - k * (x1 + spacing)));
    }
    EXPECT_NEAR(separateIncidentReflected(t, s1, s2, spacing, h, 0, 240).coefficient, 1.0, 0.02);
    EXPECT_LT(separateIncidentReflected(t, p1, p2, spacing, h, 0, 240).coefficient, 0.02);
}
