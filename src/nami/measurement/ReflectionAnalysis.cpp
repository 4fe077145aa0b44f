#include "nami/measurement/ReflectionAnalysis.hpp"

#include "nami/physics/LinearWaves.hpp"
#include "nami/physics/Spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace nami {

ReflectionResult separateIncidentReflected(const std::vector<double>& t,
                                           const std::vector<double>& eta1,
                                           const std::vector<double>& eta2, double spacing,
                                           double depth, double from, double to, double fLow,
                                           double fHigh, double g) {
    using Complex = std::complex<double>;
    if (t.size() != eta1.size() || t.size() != eta2.size())
        throw std::invalid_argument("reflection analysis: records of different lengths");
    std::size_t first = 0, count = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= from && t[i] <= to) first = count ? first : i, ++count;
    if (count < 16) throw std::invalid_argument("reflection analysis: fewer than 16 samples in the window");
    const double dt = (t[first + count - 1] - t[first]) / double(count - 1);
    const std::size_t n = count;
    std::vector<double> a = resampleUniform(t, eta1, t[first], dt, n);
    std::vector<double> b = resampleUniform(t, eta2, t[first], dt, n);
    auto removeMean = [](std::vector<double>& y) {
        double m = 0;
        for (double v : y) m += v;
        m /= double(y.size());
        for (double& v : y) v -= m;
    };
    removeMean(a), removeMean(b);
    const std::vector<Complex> A = realSpectrum(a), B = realSpectrum(b);
    ReflectionResult r;
    double eI = 0, eR = 0;
    r.fLow = 1e300;
    for (std::size_t j = 1; j < A.size(); ++j) {
        const double f = double(j) / (double(n) * dt);
        if (f < fLow || f > fHigh) continue;
        const double k = waveNumber(2 * M_PI * f, depth, g);
        const double ratio = spacing * k / (2 * M_PI);
        if (ratio <= 0.05 || ratio >= 0.45) continue;
        const Complex e = std::exp(Complex(0, k * spacing));
        // eta1 = I + R, eta2 = I/e + R e  =>  R = (eta2 - eta1/e) / (e - 1/e)
        const Complex R = (B[j] - A[j] / e) / (e - 1.0 / e);
        const Complex I = A[j] - R;
        eI += std::norm(I), eR += std::norm(R);
        r.fLow = std::min(r.fLow, f), r.fHigh = std::max(r.fHigh, f);
        ++r.components;
    }
    if (!r.components) throw std::invalid_argument("reflection analysis: no frequency in 0.05 < spacing/L < 0.45 "
                                    "within the band");
    // One-sided spectrum: a component of complex amplitude X carries variance 2 |X|^2 / n^2.
    const double scale = 2.0 / (double(n) * double(n));
    r.incidentHeight = 4 * std::sqrt(scale * eI);
    r.reflectedHeight = 4 * std::sqrt(scale * eR);
    r.coefficient = eI > 0 ? std::sqrt(eR / eI) : 0;
    return r;
}

} // namespace nami
