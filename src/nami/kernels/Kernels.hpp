#pragma once
// SPH smoothing kernels in 2-D: value types with pure W(r) and gradFactor(r), the
// normalisation precomputed for the smoothing length h.
//   grad_a W_ab = (r_a - r_b) * gradFactor(|r_ab|)   (gradFactor = (dW/dr) / r)
// References: Monaghan (1992) cubic spline; Wendland (1995) C2, 2-D normalisation
// 7/(4 pi h^2) as in Dehnen & Aly (2012); Morris (1996) quintic spline 7/(478 pi h^2).
// Each is written once, branch-free, as a template over the value type (a double, Lanes:
// a vector register's worth of them, or FloatLanes: as many floats; core/Lanes.hpp), so the pair
// loops evaluate it for a block of candidates at a time (the constants rounded to the lanes'
// precision); beyond the support it reads exactly 0.
#include "nami/core/Lanes.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

namespace nami {

// W(r), gradFactor(r) and its shape of a kernel, from its templates value(r), shape(r)
// and shapeScale() (plain overloads, so that W(0) means W(0.0)); W and the shape for a
// double and for Lanes, gradFactor for a double (the pair loops take the shape).
template <class K> struct KernelEvaluation {
    double W(double r) const { return self().value(r); }
    Lanes W(Lanes r) const { return self().value(r); }
    double gradFactor(double r) const { return self().gradShapeScale() * self().gradShape(r); }
    // gradFactor = gradShapeScale() * gradShape(r): the pair loops sum the shape and scale
    // the sums once per particle (a multiplication less per pair).
    double gradShape(double r) const { return self().shape(r); }
    Lanes gradShape(Lanes r) const { return self().shape(r); }
    FloatLanes gradShape(FloatLanes r) const { return self().shape(r); }
    double gradShapeScale() const { return self().shapeScale(); }

private:
    const K& self() const { return static_cast<const K&>(*this); }
};

struct CubicSpline : KernelEvaluation<CubicSpline> {
    static constexpr double supportFactor = 2.0; // W = 0 for r >= 2h
    static constexpr const char* name = "cubicSpline";
    double h, invH, sigma;
    explicit CubicSpline(double h_) : h(h_), invH(1 / h_), sigma(10.0 / (7.0 * M_PI * h_ * h_)) {}
    double radius() const { return supportFactor * h; }

    // W = sigma (1 - 1.5 q^2 + 0.75 q^3) for q < 1, sigma (2 - q)^3 / 4 for 1 <= q < 2,
    // i.e. sigma ((2 - q)+^3 / 4 - (1 - q)+^3).
    template <class T> T value(T r) const {
        using S = ScalarOf<T>;
        const T q = r * S(invH);
        const T a = maxLanes(2 - q, splat<T>(0)), b = maxLanes(1 - q, splat<T>(0));
        return S(sigma) * (S(0.25) * a * a * a - b * b * b);
    }
    // (dW/dr) / r = sigma / h * (3 (1 - q)+^2 - 0.75 (2 - q)+^2) / r, -> -3 sigma / h^2 as
    // q -> 0.
    double shapeScale() const { return sigma * invH; }
    template <class T> T shape(T r) const {
        using S = ScalarOf<T>;
        const T q = r * S(invH);
        const T a = maxLanes(2 - q, splat<T>(0)), b = maxLanes(1 - q, splat<T>(0));
        return select(r > 0, (3 * b * b - S(0.75) * a * a) / select(r > 0, r, splat<T>(1)),
                      splat<T>(S(-3 * invH)));
    }
};

struct WendlandC2 : KernelEvaluation<WendlandC2> {
    static constexpr double supportFactor = 2.0;
    static constexpr const char* name = "wendlandC2";
    double h, invH, halfInvH, sigma, gradScale;
    explicit WendlandC2(double h_)
        : h(h_), invH(1 / h_), halfInvH(0.5 * invH), sigma(7.0 / (4.0 * M_PI * h_ * h_)),
          gradScale(-5 * sigma * invH * invH) {}
    double radius() const { return supportFactor * h; }

    // (a = 0 from q = 2 on.)
    template <class T> T value(T r) const {
        using S = ScalarOf<T>;
        const T q = r * S(invH);
        const T a = maxLanes(1 - S(0.5) * q, splat<T>(0));
        return S(sigma) * a * a * a * a * (2 * q + 1);
    }
    // dW/dq = -5 q (1 - q/2)^3 sigma, so (dW/dr)/r = -5 sigma (1 - q/2)^3 / h^2: no 1/r.
    double shapeScale() const { return gradScale; }
    template <class T> T shape(T r) const {
        using S = ScalarOf<T>;
        const T a = maxLanes(1 - r * S(halfInvH), splat<T>(0)); // (0.5 r invH exactly)
        return a * a * a;
    }
};

struct QuinticSpline : KernelEvaluation<QuinticSpline> {
    static constexpr double supportFactor = 3.0;
    static constexpr const char* name = "quinticSpline";
    double h, invH, sigma;
    explicit QuinticSpline(double h_)
        : h(h_), invH(1 / h_), sigma(7.0 / (478.0 * M_PI * h_ * h_)) {}
    double radius() const { return supportFactor * h; }

    // W = sigma ((3 - q)+^5 - 6 (2 - q)+^5 + 15 (1 - q)+^5).
    template <class T> T value(T r) const {
        T a, b, c;
        pieces(r, a, b, c);
        const T a2 = a * a, b2 = b * b, c2 = c * c;
        return ScalarOf<T>(sigma) * (a2 * a2 * a - 6 * b2 * b2 * b + 15 * c2 * c2 * c);
    }
    // (dW/dr) / r = sigma / h * (-5 a^4 + 30 b^4 - 75 c^4) / r (0 at r = 0, where the
    // gradient's r_ab vanishes anyway).
    double shapeScale() const { return sigma * invH; }
    template <class T> T shape(T r) const {
        T a, b, c;
        pieces(r, a, b, c);
        const T a2 = a * a, b2 = b * b, c2 = c * c;
        const T d = -5 * a2 * a2 + 30 * b2 * b2 - 75 * c2 * c2;
        return select(r > 0, d / select(r > 0, r, splat<T>(1)), splat<T>(0));
    }

private:
    template <class T> void pieces(T r, T& a, T& b, T& c) const { // (3 - q)+, (2 - q)+, (1 - q)+
        const T q = r * ScalarOf<T>(invH);
        a = maxLanes(3 - q, splat<T>(0)), b = maxLanes(2 - q, splat<T>(0));
        c = maxLanes(1 - q, splat<T>(0));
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
