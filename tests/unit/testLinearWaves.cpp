// Linear wave theory against the closed forms and values of ../shared/validation/README.md.
#include "nami/boundaries/PaddleMotion.hpp"
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/physics/LinearWaves.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace nami;

TEST(LinearWaves, DispersionRelationSolvedToRoundOff) {
    const double g = 9.81;
    for (double h : {0.05, 0.5, 1.0, 20.0})
        for (double T : {0.5, 1.0, 1.6, 2.5, 10.0}) {
            const double w = 2 * M_PI / T, k = waveNumber(w, h);
            EXPECT_NEAR(w * w, g * k * std::tanh(k * h), 1e-12 * w * w) << "h " << h << " T " << T;
        }
    // Deep and shallow limits.
    EXPECT_NEAR(waveNumber(2 * M_PI, 100.0), 4 * M_PI * M_PI / g, 1e-9);
    EXPECT_NEAR(waveNumber(0.01, 1.0), 0.01 / std::sqrt(g), 1e-7);
}

TEST(LinearWaves, StandingWavePeriodsOfTheValidationTable) {
    // l = 2 m, d = 1 m: T1 = 1.671 s, T2 = 1.134 s.
    for (auto [n, T] : {std::pair<int, double>{1, 1.671}, {2, 1.134}}) {
        const double k = n * M_PI / 2.0;
        EXPECT_NEAR(2 * M_PI / std::sqrt(9.81 * k * std::tanh(k * 1.0)), T, 0.0005);
    }
}

TEST(LinearWaves, PistonTransferFunctionLimits) {
    EXPECT_NEAR(pistonTransfer(1e-3) / 1e-3, 1.0, 1e-3); // shallow: H/S -> kh
    EXPECT_NEAR(pistonTransfer(20.0), 2.0, 1e-9);        // deep: 2
    EXPECT_EQ(pistonTransfer(1000.0), 2.0);              // no overflow for short waves
    EXPECT_NEAR(pistonTransfer(19.999), 2.0, 1e-15);     // continuous where the limit takes over
    EXPECT_NEAR(pistonTransfer(1.0), 2 * (std::cosh(2.0) - 1) / (std::sinh(2.0) + 2), 1e-15);
    EXPECT_LT(ursellNumber(0.1, 3.24, 0.5), 26);
}

TEST(PaddleMotion, RegularStrokeFromTransferFunction) {
    auto d =
        parseDictionary("type regular; waveHeight 0.1; wavePeriod 1.6; depth 0.5; rampPeriods 2;",
                        "constant/waveProperties");
    auto m = readPaddleMotion(*d, 0.5, ".");
    const double k = waveNumber(2 * M_PI / 1.6, 0.5), S = 0.1 / pistonTransfer(k * 0.5);
    double lo, hi;
    m->range(3.2, 8.0, lo, hi); // after the ramp
    EXPECT_NEAR(hi, S / 2, 1e-4);
    EXPECT_NEAR(lo, -S / 2, 1e-4);
    EXPECT_EQ(m->displacement(0), 0.0);
    EXPECT_NEAR(m->velocity(4.0), S / 2 * (2 * M_PI / 1.6) * std::cos(2 * M_PI / 1.6 * 4.0), 1e-6);
}

TEST(PaddleMotion, BadInputNamed) {
    auto d = parseDictionary("type regular; waveHeight 0.5; wavePeriod 1.6; depth 0.5;",
                             "constant/waveProperties");
    EXPECT_THROW(readPaddleMotion(*d, 0.5, "."), InputError);
    auto e = parseDictionary("type regularr;", "constant/waveProperties");
    try {
        readPaddleMotion(*e, 0.5, ".");
        FAIL();
    } catch (const InputError& x) {
        EXPECT_NE(std::string(x.what()).find("did you mean 'regular'?"), std::string::npos)
            << x.what();
    }
}

TEST(CubicSpline1D, ExactForLinesCloseForSmoothData) {
    std::vector<double> t, lin, sine;
    for (int i = 0; i <= 40; ++i)
        t.push_back(0.1 * i + 0.01 * (i % 3)), lin.push_back(2 * t.back() - 1),
            sine.push_back(std::sin(t.back()));
    CubicSpline1D a(t, lin), b(t, sine);
    for (double x = 0.05; x < 3.9; x += 0.0137) {
        EXPECT_NEAR(a(x), 2 * x - 1, 1e-12);
        EXPECT_NEAR(b(x), std::sin(x), 2e-4); // natural ends lose a little near the ends
    }
}

TEST(PaddleMotion, TimeSeriesDisplacementAndVelocityFiles) {
    const auto dir = std::filesystem::temp_directory_path() / "nami_paddle";
    std::filesystem::create_directories(dir / "constant");
    {
        std::ofstream x(dir / "constant" / "x.dat"), u(dir / "constant" / "u.dat");
        x << "# t X\n";
        u << "# t U\n";
        for (int i = 0; i <= 400; ++i) {
            const double t = 0.01 * i;
            x << t << " " << 0.05 * std::sin(2 * M_PI * t / 1.6) << "\n";
            u << t << " " << 0.05 * (2 * M_PI / 1.6) * std::cos(2 * M_PI * t / 1.6) << "\n";
        }
    }
    auto dx = parseDictionary("type timeSeries; file \"x.dat\";", "constant/waveProperties");
    auto du = parseDictionary("type timeSeries; file \"u.dat\"; quantity velocity;",
                              "constant/waveProperties");
    auto mx = readPaddleMotion(*dx, 0.5, dir.string()),
         mu = readPaddleMotion(*du, 0.5, dir.string());
    for (double t = 0.5; t < 3.5; t += 0.123) {
        EXPECT_NEAR(mx->displacement(t), 0.05 * std::sin(2 * M_PI * t / 1.6), 2e-6);
        EXPECT_NEAR(mu->displacement(t), 0.05 * std::sin(2 * M_PI * t / 1.6), 2e-4); // trapezoid
        EXPECT_NEAR(mx->velocity(t), 0.05 * 2 * M_PI / 1.6 * std::cos(2 * M_PI * t / 1.6), 1e-4);
    }
    EXPECT_DOUBLE_EQ(mx->displacement(100.0), mx->displacement(4.0)); // holds its last value
    auto missing =
        parseDictionary("type timeSeries; file \"nope.dat\";", "constant/waveProperties");
    try {
        readPaddleMotion(*missing, 0.5, dir.string());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("constant/waveProperties:1: keyword 'file'"),
                  std::string::npos)
            << e.what();
    }
}

TEST(PaddleMotion, TargetElevationOfATwoColumnTimeSeriesIsLinearTheorys) {
    // 'X = S/2 sin(w t)' ramped in over 2 periods, 20 periods: without a third column the
    // target elevation at the face (what absorption compares with) is m1 S/2 cos(w t), and
    // finite at every time (the transfer function must not overflow for short waves).
    const auto dir = std::filesystem::temp_directory_path() / "nami_paddle_target";
    std::filesystem::create_directories(dir / "constant");
    const double T = 1.6, w = 2 * M_PI / T, S = 0.1, h = 0.5;
    {
        std::ofstream x(dir / "constant" / "x.dat");
        for (int i = 0; i <= 3200; ++i) {
            const double t = 0.01 * i, r = t < 2 * T ? 0.5 * (1 - std::cos(M_PI * t / (2 * T))) : 1.0;
            x << t << " " << r * 0.5 * S * std::sin(w * t) << "\n";
        }
    }
    auto d = parseDictionary("type timeSeries; file \"x.dat\";", "constant/waveProperties");
    auto m = readPaddleMotion(*d, h, dir.string());
    const double m1 = pistonTransfer(waveNumber(w, h) * h);
    EXPECT_NEAR(m->period(), T, 0.02);
    for (double t = 0; t <= 32; t += 0.05) ASSERT_TRUE(std::isfinite(m->targetElevation(t))) << t;
    for (double t = 8; t < 24; t += 0.137)
        EXPECT_NEAR(m->targetElevation(t), m1 * 0.5 * S * std::cos(w * t), 0.02 * m1 * 0.5 * S) << t;
}
