#include "nami/physics/Spectrum.hpp"

// Debian's VTK 9.1 builds its kissfft in double precision, but its installed header falls
// back to float unless told so: without this the calls would not link.
#ifndef kiss_fft_scalar
#define kiss_fft_scalar double
#endif
#include <vtkFFT.h>

#include <algorithm>
#include <stdexcept>
#include <type_traits>

namespace nami {

static_assert(std::is_same_v<vtkFFT::ScalarNumber, double>, "vtkFFT in double precision");

std::vector<std::complex<double>> realSpectrum(const std::vector<double>& y) {
    if (y.empty()) return {};
    const std::vector<vtkFFT::ComplexNumber> s = vtkFFT::RFft(y);
    std::vector<std::complex<double>> r(s.size());
    for (std::size_t j = 0; j < s.size(); ++j) r[j] = {s[j].r, s[j].i};
    return r;
}

std::vector<double> inverseRealSpectrum(const std::vector<std::complex<double>>& spectrum,
                                        std::size_t n) {
    if (n % 2 || spectrum.size() != n / 2 + 1)
        throw std::invalid_argument("inverseRealSpectrum: needs an even n and n/2 + 1 components");
    std::vector<vtkFFT::ComplexNumber> s(spectrum.size());
    for (std::size_t j = 0; j < s.size(); ++j) s[j].r = spectrum[j].real(), s[j].i = spectrum[j].imag();
    std::vector<double> y = vtkFFT::IRFft(s);
    return y;
}

std::vector<double> resampleUniform(const std::vector<double>& t, const std::vector<double>& y,
                                    double t0, double dt, std::size_t n) {
    std::vector<double> r(n, y.empty() ? 0.0 : y.front());
    if (t.size() < 2) return r;
    std::size_t k = 1;
    for (std::size_t i = 0; i < n; ++i) {
        const double ti = t0 + double(i) * dt;
        if (ti <= t.front()) { r[i] = y.front(); continue; }
        if (ti >= t.back()) { r[i] = y.back(); continue; }
        while (t[k] < ti) ++k;
        const double w = (ti - t[k - 1]) / (t[k] - t[k - 1]);
        r[i] = y[k - 1] + w * (y[k] - y[k - 1]);
    }
    return r;
}

} // namespace nami
