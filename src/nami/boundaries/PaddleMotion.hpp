#pragma once
// PaddleMotion: the horizontal displacement X(t) of a piston wavemaker, read from the
// 'wavemaker' sub-dictionary of constant/waveProperties:
//
//   wavemaker
//   {
//       type        regular;    // regular | timeSeries
//       waveHeight  0.1;        // H [m], target height of the generated wave
//       wavePeriod  1.6;        // T [s]
//       depth       0.5;        // still-water depth at the paddle [m] (default: from 0/)
//       rampPeriods 2;          // smooth start: X multiplied by (1 - cos(pi t / Tr)) / 2
//       secondOrder yes;        // Madsen (1971) correction against the free 2nd harmonic
//       phase       0;          // [rad]
//       stopTime    40;         // optional: a wave train; from here X ramps down as it rose
//   }
//   wavemaker { type timeSeries; file "paddle.dat"; quantity displacement; }
//       'file' holds rows "t X" (or "t U" for quantity velocity), '#' comments allowed;
//       interpolated by a natural cubic spline (C2: smooth velocity and acceleration).
//       Before the first time the paddle holds its first value, after the last its last.
//       A third column, if present, is the elevation the motion is meant to make at the
//       paddle face (fitWavemaker writes it); otherwise linear theory gives it.
//   Either may add 'activeAbsorption yes;' (or a sub-dictionary): see ActiveAbsorption,
//   and 'volumeCompensation yes;' (likewise): see VolumeCompensation.
//
// Regular waves: S = H / m1 with m1 = pistonTransfer(kh) (Biesel), and
//   X(t) = r(t) [ S/2 sin(w t + phase) + S2 sin(2 (w t + phase)) ],  S2 from Madsen.
// Velocity and acceleration are central differences of X (step 1e-4 s), exact enough
// for the wall-pressure extrapolation and continuity.
#include "nami/dictionary/Dictionary.hpp"

#include <memory>
#include <string>
#include <vector>

namespace nami {

class PaddleMotion {
public:
    virtual ~PaddleMotion() = default;
    virtual double displacement(double t) const = 0;
    virtual std::string describe() const = 0;
    // Surface elevation at the paddle face of the progressive waves this motion is meant
    // to make (active absorption subtracts it from the measured level).
    virtual double targetElevation(double t) const = 0;
    // The period of the waves it makes (regular) or of its spectral peak (time series).
    virtual double period() const = 0;
    // True when the motion repeats with that period (regular waves).
    virtual bool periodic() const { return false; }
    // Where a recorded motion ends (after it the paddle stands where the record ends);
    // never for a motion of its own (regular waves).
    virtual double recordEnd() const { return 1e300; }
    double velocity(double t) const;
    double acceleration(double t) const;
    // Smallest and largest X over [t0, t1] (sampled every 1e-3 s), for checks.
    void range(double t0, double t1, double& lo, double& hi) const;
};

std::unique_ptr<PaddleMotion> readPaddleMotion(const Dictionary& wavemaker, double depth,
                                               const std::string& caseDir);

// A natural cubic spline through (t, y); exposed for tests.
class CubicSpline1D {
public:
    CubicSpline1D() = default;
    CubicSpline1D(std::vector<double> t, std::vector<double> y);
    double operator()(double t) const;
    double front() const { return t_.front(); }
    double back() const { return t_.back(); }

private:
    std::vector<double> t_, y_, m_; // m: second derivatives at the knots
};

} // namespace nami
