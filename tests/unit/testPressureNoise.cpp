// The checkerboard measure on synthetic fields: a hydrostatic tank (walls below and at the
// sides carry the field on, as the solver's wall pressure does) reads no noise; the same
// field with a checkerboard of amplitude A added reads about A (its neighbours' average
// nearly cancels, so p - p~ is A give or take the cancellation's remainder).
#include "nami/measurement/PressureNoise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace nami;

namespace {
// Water 1 m wide and 0.5 m deep on the lattice (dx/2 off the walls), 3 wall layers below and
// on both sides; p = rho0 g (H - z) everywhere (the walls' extrapolation), plus
// checker * (-1)^(i+j) on the fluid.
Particles tank(double dx, double checker) {
    const double H = 0.5, rho0 = 1000, g = 9.81;
    Particles pa;
    const int nx = int(std::lround(1.0 / dx)), nz = int(std::lround(H / dx));
    for (int i = -3; i < nx + 3; ++i)
        for (int j = -3; j < nz; ++j) {
            const bool fluid = i >= 0 && i < nx && j >= 0;
            const double x = (i + 0.5) * dx, z = (j + 0.5) * dx;
            pa.add(x, z, rho0 * dx * dx, rho0, fluid ? ParticleType::Fluid : ParticleType::Wall);
            pa.p.back() = rho0 * g * (H - z) + (fluid ? checker * ((i + j) % 2 ? -1.0 : 1.0) : 0.0);
        }
    return pa;
}
} // namespace

TEST(PressureNoise, SmoothFieldReadsNothingAndACheckerboardReadsItsAmplitude) {
    const double dx = 0.02, rho0gdx = 1000 * 9.81 * dx;
    const Kernel k = makeKernel("wendlandC2", 2 * dx);
    const PressureNoise smooth = measurePressureNoise(tank(dx, 0), k, dx);
    const double A = 0.5 * rho0gdx;
    const PressureNoise noisy = measurePressureNoise(tank(dx, A), k, dx);
    std::printf("hydrostatic: rms %.3g Pa (%.3g rho0 g dx), max %.3g Pa, %zu interior of 1250; "
                "checkerboard A = %.3g Pa: rms %.3g Pa (%.3g A)\n",
                smooth.rms, smooth.rms / rho0gdx, smooth.max, smooth.interior, A, noisy.rms,
                noisy.rms / A);
    // The top rows (a one-sided support) are left out, every other fluid particle is measured.
    EXPECT_GT(smooth.interior, 1250u * 8 / 10);
    EXPECT_LT(smooth.interior, 1250u);
    EXPECT_LT(smooth.max, 1e-4 * rho0gdx); // the fitted plane is the field itself
    EXPECT_GT(noisy.rms, 0.8 * A);
    EXPECT_LT(noisy.rms, 1.5 * A);
}

// A disordered arrangement (the lattice jittered by up to 0.45 dx, as in broken water) with
// a smooth field (hydrostatic plus a gentle curvature) must read as smooth: no particle's
// fit may extrapolate from a stencil that lies nearly on a line. Such fits once read a
// 6 kPa field as 150 kPa at one particle, and that particle alone made the RMS of the
// flare's hard case 9.6 rho0 g dx.
TEST(PressureNoise, DisorderedParticlesInASmoothFieldReadSmooth) {
    const double dx = 0.02, rho0gdx = 1000 * 9.81 * dx;
    const Kernel k = makeKernel("wendlandC2", 2 * dx);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> jitter(-0.45 * dx, 0.45 * dx);
    double worst = 0;
    std::size_t measured = 0;
    for (int trial = 0; trial < 20; ++trial) {
        Particles pa = tank(dx, 0);
        for (std::size_t i = 0; i < pa.size(); ++i) {
            if (pa.isFluid(i)) pa.x[i] += jitter(random), pa.z[i] += jitter(random);
            // p = rho0 g (H - z) + 2 kPa (x - 0.5)^2 / (0.5 m)^2, smooth on the 1 m scale
            // (the walls carry it on)
            const double s = (pa.x[i] - 0.5) / 0.5;
            pa.p[i] = 1000 * 9.81 * (0.5 - pa.z[i]) + 2000 * s * s;
        }
        const PressureNoise n = measurePressureNoise(pa, k, dx);
        worst = std::max(worst, n.max);
        measured += n.interior;
    }
    // The curvature's own share: O(dx^2 d2p/dx2) = 0.02^2 * 16 kPa/m^2 ~ 6 Pa.
    std::printf("disordered, smooth field: largest residual %.3g Pa (%.3g rho0 g dx) over %zu "
                "particle fits\n",
                worst, worst / rho0gdx, measured);
    EXPECT_GT(measured, 20u * 1250 * 6 / 10);
    EXPECT_LT(worst, 0.25 * rho0gdx);
}
