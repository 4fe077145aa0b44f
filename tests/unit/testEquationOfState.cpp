// Tait equation of state: inverse, hydrostatic equilibrium and internal energy, against
// the closed forms of ../shared/validation/README.md.
#include "nami/physics/TaitEos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace nami;

TEST(TaitEos, InverseAndHydrostaticEquilibrium) {
    const TaitEos eos(1000, 20, 7);
    EXPECT_DOUBLE_EQ(eos.B, 1000 * 400 / 7.0);
    for (double rho : {990.0, 1000.0, 1013.0})
        EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-9);
    // dp/dz = -rho g holds for the hydrostatic density profile (central differences).
    const double g = 9.81, H = 0.8;
    for (double z = 0.05; z < 0.8; z += 0.1) {
        const double e = 1e-5;
        const double dpdz = (eos.pressure(eos.hydrostaticDensity(H - (z + e), g)) -
                             eos.pressure(eos.hydrostaticDensity(H - (z - e), g))) /
                            (2 * e);
        EXPECT_NEAR(dpdz, -eos.hydrostaticDensity(H - z, g) * g, 1e-4);
    }
}

TEST(TaitEos, InternalEnergyIsIntegralOfPOverRhoSquared) {
    const TaitEos eos(1000, 30, 7);
    EXPECT_DOUBLE_EQ(eos.internalEnergy(1000), 0);
    const double rho = 1020, e = 1e-4;
    const double dedrho = (eos.internalEnergy(rho + e) - eos.internalEnergy(rho - e)) / (2 * e);
    EXPECT_NEAR(dedrho, eos.pressure(rho) / (rho * rho), 1e-6 * eos.pressure(rho) / (rho * rho));
}

// The whole powers by squaring: against pow to a few ulps, for each exponent the loop and its
// shortcuts (7 and 3, gamma 7's) take; and the shortcuts give the loop's very bits (the
// solver's results must not move with them).
TEST(TaitEos, WholePowersMatchPowAndTheSquaringLoop) {
    auto squaringLoop = [](double x, int n) {
        double r = 1;
        for (; n; n >>= 1, x *= x)
            if (n & 1) r *= x;
        return r;
    };
    int checked = 0;
    for (int n = 0; n <= 15; ++n)
        for (double x = 0.5; x < 1.6; x += 0.0137) {
            const double p = TaitEos::wholePower(x, n);
            EXPECT_EQ(p, squaringLoop(x, n)) << "x " << x << " n " << n;
            EXPECT_NEAR(p, std::pow(x, n), 8 * std::numeric_limits<double>::epsilon() * p)
                << "x " << x << " n " << n;
            ++checked;
        }
    EXPECT_GT(checked, 1000);
    const TaitEos eos(1000, 30, 7);
    for (double rho : {930.0, 1000.0, 1000.3, 1071.0}) {
        EXPECT_NEAR(eos.pressure(rho), eos.B * (std::pow(rho / 1000, 7) - 1),
                    1e-12 * eos.B * std::pow(rho / 1000, 7));
        EXPECT_NEAR(eos.soundSpeed(rho), 30 * std::pow(rho / 1000, 3), 1e-13 * 30);
    }
}
