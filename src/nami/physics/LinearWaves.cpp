#include "nami/physics/LinearWaves.hpp"

#include <cmath>

namespace nami {

double waveNumber(double omega, double depth, double g) {
    const double y = omega * omega * depth / g;
    const double poly =
        1 +
        y * (0.6666666666 +
             y * (0.3555555555 +
                  y * (0.1608465608 + y * (0.0632098765 + y * (0.0217540484 + y * 0.0065407983)))));
    double kh = std::sqrt(y * y + y / poly);
    for (int it = 0; it < 50; ++it) { // Newton on f(kh) = kh tanh(kh) - y
        const double t = std::tanh(kh);
        const double f = kh * t - y;
        const double df = t + kh * (1 - t * t);
        const double step = f / df;
        kh -= step;
        if (std::fabs(step) < 1e-15 * kh) break;
    }
    return kh / depth;
}

double pistonTransfer(double kh) {
    // Deep water: 2 to round-off beyond kh = 20, where cosh and sinh would overflow later.
    if (kh > 20) return 2.0;
    return 2 * (std::cosh(2 * kh) - 1) / (std::sinh(2 * kh) + 2 * kh);
}

double madsenSecondOrderAmplitude(double H, double depth, double k) {
    const double kh = k * depth;
    const double s = std::sinh(kh);
    return H * H / (32 * depth) * (3 * std::cosh(kh) / (s * s * s) - 2 / pistonTransfer(kh));
}

double ursellNumber(double H, double L, double depth) {
    return H * L * L / (depth * depth * depth);
}

} // namespace nami

namespace nami {

double stokesSecondHarmonicAmplitude(double H, double depth, double k) {
    const double kh = k * depth, s = std::sinh(kh);
    return H * H * k / 16 * std::cosh(kh) * (2 + std::cosh(2 * kh)) / (s * s * s);
}

} // namespace nami
