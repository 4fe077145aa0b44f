#include "nami/physics/PistonSpectrum.hpp"

#include "nami/physics/LinearWaves.hpp"
#include "nami/physics/Spectrum.hpp"

#include <cmath>

namespace nami {

namespace {

using Complex = std::complex<double>;

std::size_t paddedLength(std::size_t n) {
    std::size_t m = 1;
    while (m < 2 * n) m *= 2;
    return m;
}

// y zero-padded to m samples, each component multiplied by factor(omega), transformed
// back and cut to y's length.
template <class Factor>
std::vector<double> filterReal(const std::vector<double>& y, double dt, Factor factor) {
    if (y.empty()) return {};
    const std::size_t m = paddedLength(y.size());
    std::vector<double> padded(m, 0.0);
    std::copy(y.begin(), y.end(), padded.begin());
    std::vector<Complex> spec = realSpectrum(padded);
    for (std::size_t j = 0; j < spec.size(); ++j)
        spec[j] *= factor(2 * M_PI * double(j) / (double(m) * dt));
    std::vector<double> out = inverseRealSpectrum(spec, m);
    out.resize(y.size());
    return out;
}

bool inBand(double omega, FrequencyBand band) {
    const double f = omega / (2 * M_PI);
    return omega > 0 && f >= band.low && f <= band.high;
}

} // namespace

std::vector<double> pistonElevation(const std::vector<double>& X, double dt, double depth,
                                    double distance, FrequencyBand band, double g) {
    return filterReal(X, dt, [&](double omega) -> Complex {
        if (!inBand(omega, band)) return 0.0;
        const double k = waveNumber(omega, depth, g);
        return Complex(0, 1) * pistonTransfer(k * depth) * std::exp(Complex(0, -k * distance));
    });
}

std::vector<double> pistonDisplacement(const std::vector<double>& eta, double dt, double depth,
                                       double distance, FrequencyBand band, double g) {
    return filterReal(eta, dt, [&](double omega) -> Complex {
        if (!inBand(omega, band)) return 0.0;
        const double k = waveNumber(omega, depth, g);
        return Complex(0, -1) / pistonTransfer(k * depth) * std::exp(Complex(0, k * distance));
    });
}

double peakFrequency(const std::vector<double>& y, double dt) {
    if (y.size() < 4) return 0;
    const std::vector<Complex> spec = realSpectrum(y);
    std::size_t best = 1;
    for (std::size_t j = 1; j < spec.size(); ++j)
        if (std::norm(spec[j]) > std::norm(spec[best])) best = j;
    return double(best) / (double(y.size()) * dt);
}

} // namespace nami
