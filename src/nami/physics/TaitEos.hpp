#pragma once
// Tait equation of state of weakly-compressible SPH (Monaghan 1994; Batchelor 1967):
//   p = B ((rho/rho0)^gamma - 1),  B = rho0 c0^2 / gamma.
#include <cmath>

namespace nami {

struct TaitEos {
    double rho0 = 1000, c0 = 30, gamma = 7, B = rho0 * c0 * c0 / gamma;
    // gamma a whole odd number (7, as nearly always): the powers of pressure() and
    // soundSpeed() by multiplication, a few times cheaper than std::pow (0 = use pow).
    int wholeGamma = 7;

    TaitEos() = default;
    TaitEos(double rho0_, double c0_, double gamma_)
        : rho0(rho0_), c0(c0_), gamma(gamma_), B(rho0_ * c0_ * c0_ / gamma_),
          wholeGamma(gamma_ >= 1 && gamma_ <= 15 && gamma_ == std::floor(gamma_) &&
                             int(gamma_) % 2 == 1
                         ? int(gamma_)
                         : 0) {}

    double pressure(double rho) const {
        const double x = rho / rho0;
        return B * ((wholeGamma ? wholePower(x, wholeGamma) : std::pow(x, gamma)) - 1);
    }
    double density(double p) const { // (p = 0, as at a dry wall particle: no power taken)
        return p == 0 ? rho0 : rho0 * std::pow(1 + p / B, 1 / gamma);
    }
    double soundSpeed(double rho) const {
        const double x = rho / rho0;
        return c0 *
               (wholeGamma ? wholePower(x, (wholeGamma - 1) / 2) : std::pow(x, 0.5 * (gamma - 1)));
    }
    static double wholePower(double x, int n) { // x^n, n >= 0, by squaring
        // The usual powers (gamma 7: x^7 for the pressure, x^3 for the sound speed) without
        // the loop's branches, the very products it forms (1 x = x): the same bits.
        if (n == 7) {
            const double x2 = x * x;
            return (x * x2) * (x2 * x2);
        }
        if (n == 3) return x * (x * x);
        double r = 1;
        for (; n; n >>= 1, x *= x)
            if (n & 1) r *= x;
        return r;
    }

    // Internal energy per unit mass, e(rho0) = 0: de = (p / rho^2) drho integrated.
    double internalEnergy(double rho) const {
        auto e = [&](double r) {
            return B / ((gamma - 1) * rho0) * std::pow(r / rho0, gamma - 1) + B / r;
        };
        return e(rho) - e(rho0);
    }

    // Exact discrete hydrostatic equilibrium at depth d below the surface (gravity g):
    //   (rho/rho0)^(gamma-1) = 1 + (gamma-1) g d / c0^2.
    double hydrostaticDensity(double depth, double g) const {
        return rho0 * std::pow(1 + (gamma - 1) * g * depth / (c0 * c0), 1 / (gamma - 1));
    }
};

} // namespace nami
