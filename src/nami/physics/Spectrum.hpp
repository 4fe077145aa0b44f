#pragma once
// Spectrum: the discrete Fourier transform of a real record, through VTK's vtkFFT (kissfft,
// in double precision). Forward X_j = sum_n y_n e^{-2 pi i j n / N}, j = 0 .. N/2; the
// inverse is normalised, so inverseRealSpectrum(realSpectrum(y), N) == y. Component j
// has the frequency j / (N dt), i.e. time dependence e^{+i omega t}. The inverse needs an
// even N (vtkFFT's IRFft returns 2 (N/2) samples).
#include <complex>
#include <cstddef>
#include <vector>

namespace nami {

std::vector<std::complex<double>> realSpectrum(const std::vector<double>& y);
std::vector<double> inverseRealSpectrum(const std::vector<std::complex<double>>& spectrum,
                                        std::size_t n);

// Values of the samples (t, y) at t0, t0 + dt, ... (n of them), linear interpolation.
std::vector<double> resampleUniform(const std::vector<double>& t, const std::vector<double>& y,
                                    double t0, double dt, std::size_t n);

} // namespace nami
