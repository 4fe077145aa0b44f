#pragma once
// Linear (and second-order) water-wave theory used by the wavemaker and the tests.
// References: Hunt (1979) dispersion approximation; Biesel piston transfer function
// (Dean & Dalrymple 1991); Madsen (1971) second-order piston correction in the form of
// Altomare et al. (2017, Coastal Eng. 127).

namespace nami {

// Wavenumber k [1/m] with omega^2 = g k tanh(k h): Hunt's approximation, then Newton.
double waveNumber(double omega, double depth, double g = 9.81);

// Piston wave height over full stroke, H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh).
double pistonTransfer(double kh);

// Amplitude S2 of the second-harmonic paddle motion sin(2 omega t) that cancels most of the
// free second harmonic (Madsen 1971):  S2 = H^2 / (32 h) (3 cosh kh / sinh^3 kh - 2 / m1),
// m1 = H/S the linear transfer function.
double madsenSecondOrderAmplitude(double waveHeight, double depth, double k);

// Ursell number H L^2 / h^3.
double ursellNumber(double waveHeight, double wavelength, double depth);

} // namespace nami

namespace nami {

// Bound second-harmonic amplitude of a Stokes wave of height H (Stokes 1847):
//   a2 = H^2 k / 16 cosh kh (2 + cosh 2kh) / sinh^3 kh.
double stokesSecondHarmonicAmplitude(double waveHeight, double depth, double k);

} // namespace nami
