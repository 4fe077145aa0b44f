#pragma once
// PistonSpectrum: linear piston-wavemaker theory applied per frequency component of a
// record sampled at a constant step (Biesel's transfer function m1(kh) = H/S, with the
// propagation phase k d to a gauge at distance d), through Spectrum's FFT.
//
// Convention: a piston displacement X(t) = S/2 sin(w t) makes the progressive wave
// eta(x, t) = m1 S/2 cos(w t - k x) in front of it; per component eta^ = i m1 X^ e^{-ikd}.
// Records are zero-padded to twice their length (and to a power of two) so that the
// propagation shift does not wrap around the ends.
#include <vector>

namespace nami {

struct FrequencyBand {
    double low = 0, high = 1e300; // [Hz]; components outside are set to zero
};

// Surface elevation at distance d (0: the paddle face) of the progressive waves the
// piston motion X (sampled every dt) generates, linear theory.
std::vector<double> pistonElevation(const std::vector<double>& X, double dt, double depth,
                                    double distance, FrequencyBand band, double g = 9.81);

// The inverse: the piston displacement whose linear waves give 'eta' (sampled every dt) at
// distance d, with the components outside 'band' removed.
std::vector<double> pistonDisplacement(const std::vector<double>& eta, double dt, double depth,
                                       double distance, FrequencyBand band, double g = 9.81);

// Frequency [Hz] of the largest component of the record's spectrum (its peak).
double peakFrequency(const std::vector<double>& y, double dt);

} // namespace nami
