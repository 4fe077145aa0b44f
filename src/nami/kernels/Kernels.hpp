#pragma once
// SPH smoothing kernels in 2-D: value types with pure W(r) and gradFactor(r), the
// normalisation precomputed for the smoothing length h.
//   grad_a W_ab = (r_a - r_b) * gradFactor(|r_ab|)   (gradFactor = (dW/dr) / r)
// References: Monaghan (1992) cubic spline; Wendland (1995) C2, 2-D normalisation
// 7/(4 pi h^2) as in Dehnen & Aly (2012); Morris (1996) quintic spline 7/(478 pi h^2).
#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

namespace nami {

struct CubicSpline {
    static constexpr double supportFactor = 2.0; // W = 0 for r >= 2h
    static constexpr const char* name = "cubicSpline";
    double h, invH, sigma;
    explicit CubicSpline(double h_) : h(h_), invH(1 / h_), sigma(10.0 / (7.0 * M_PI * h_ * h_)) {}
    double radius() const { return supportFactor * h; }
    double W(double r) const {
        const double q = r * invH;
        if (q < 1) return sigma * (1 - 1.5 * q * q + 0.75 * q * q * q);
        if (q < 2) return sigma * 0.25 * (2 - q) * (2 - q) * (2 - q);
        return 0;
    }
    double gradFactor(double r) const {
        const double q = r * invH;
        double dWdq = 0;
        if (q < 1)
            dWdq = sigma * (-3 * q + 2.25 * q * q);
        else if (q < 2)
            dWdq = -0.75 * sigma * (2 - q) * (2 - q);
        return r > 0 ? dWdq * invH / r : (q < 1 ? -3 * sigma * invH * invH : 0);
    }
};

struct WendlandC2 {
    static constexpr double supportFactor = 2.0;
    static constexpr const char* name = "wendlandC2";
    double h, invH, sigma, gradScale;
    explicit WendlandC2(double h_)
        : h(h_), invH(1 / h_), sigma(7.0 / (4.0 * M_PI * h_ * h_)),
          gradScale(-5 * sigma * invH * invH) {}
    double radius() const { return supportFactor * h; }
    // Without a branch (a = 0 from q = 2 on): pairs just outside the support, which the
    // neighbour list's skin brings in, cost no mispredicted jump.
    double W(double r) const {
        const double q = r * invH;
        const double a = std::max(1 - 0.5 * q, 0.0);
        return sigma * a * a * a * a * (2 * q + 1);
    }
    double gradFactor(double r) const {
        // dW/dq = -5 q (1 - q/2)^3 sigma, so (dW/dr)/r = -5 sigma (1 - q/2)^3 / h^2: no 1/r.
        const double a = std::max(1 - 0.5 * r * invH, 0.0);
        return gradScale * a * a * a;
    }
};

struct QuinticSpline {
    static constexpr double supportFactor = 3.0;
    static constexpr const char* name = "quinticSpline";
    double h, invH, sigma;
    explicit QuinticSpline(double h_)
        : h(h_), invH(1 / h_), sigma(7.0 / (478.0 * M_PI * h_ * h_)) {}
    double radius() const { return supportFactor * h; }
    double W(double r) const {
        const double q = r * invH;
        if (q >= 3) return 0;
        const double a = 3 - q, b = 2 - q, c = 1 - q;
        double w = a * a * a * a * a;
        if (q < 2) w -= 6 * b * b * b * b * b;
        if (q < 1) w += 15 * c * c * c * c * c;
        return sigma * w;
    }
    double gradFactor(double r) const {
        const double q = r * invH;
        if (q >= 3) return 0;
        const double a = 3 - q, b = 2 - q, c = 1 - q;
        double d = -5 * a * a * a * a;
        if (q < 2) d += 30 * b * b * b * b;
        if (q < 1) d -= 75 * c * c * c * c;
        return r > 0 ? sigma * d * invH / r : 0;
    }
};

using Kernel = std::variant<CubicSpline, WendlandC2, QuinticSpline>;

// Kernel by name; throws std::invalid_argument listing the valid names.
Kernel makeKernel(const std::string& name, double h);
std::vector<std::string> kernelNames();
double kernelSupportFactor(const std::string& name);
inline double kernelRadius(const Kernel& k) {
    return std::visit([](const auto& kk) { return kk.radius(); }, k);
}

} // namespace nami
