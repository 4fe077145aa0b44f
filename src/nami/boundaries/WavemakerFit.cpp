#include "nami/boundaries/WavemakerFit.hpp"

#include "nami/measurement/WaveStatistics.hpp"
#include "nami/physics/Spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nami {

namespace {

// 0 at t.front() and at 'end' (and beyond it), rising to 1 over 'taper' seconds (cosine).
std::vector<double> taperWeights(const std::vector<double>& t, double taper, double end) {
    std::vector<double> w(t.size(), 1.0);
    if (t.empty()) return w;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double edge = std::min(t[i] - t.front(), end - t[i]);
        if (edge <= 0) w[i] = 0;
        else if (edge < taper) w[i] = 0.5 * (1 - std::cos(M_PI * edge / taper));
    }
    return w;
}

std::vector<double> times(double t0, double dt, std::size_t n) {
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = t0 + double(i) * dt;
    return t;
}

PaddleSignal signalFor(std::vector<double> t, std::vector<double> X, double dt,
                       const WavemakerFitSettings& s) {
    PaddleSignal p;
    p.etaPaddle = pistonElevation(X, dt, s.depth, 0.0, s.band, s.g);
    p.t = std::move(t), p.X = std::move(X);
    return p;
}

double step(const std::vector<double>& t) {
    if (t.size() < 2) throw std::invalid_argument("a record needs at least two samples");
    return (t.back() - t.front()) / double(t.size() - 1);
}

} // namespace

TimeRecord uniformRecord(const TimeRecord& r) {
    const double dt = step(r.t);
    TimeRecord u;
    u.t = times(r.t.front(), dt, r.t.size());
    u.y = resampleUniform(r.t, r.y, r.t.front(), dt, r.t.size());
    return u;
}

PaddleSignal firstGuessPaddle(const TimeRecord& target, const WavemakerFitSettings& s) {
    const TimeRecord u = uniformRecord(target);
    const double dt = step(u.t);
    const std::vector<double> w = taperWeights(u.t, s.taper, u.t.back());
    std::vector<double> eta(u.y.size());
    for (std::size_t i = 0; i < eta.size(); ++i) eta[i] = w[i] * u.y[i];
    std::vector<double> X = pistonDisplacement(eta, dt, s.depth, s.distance, s.band, s.g);
    for (std::size_t i = 0; i < X.size(); ++i) X[i] *= w[i];
    return signalFor(u.t, std::move(X), dt, s);
}

PaddleSignal correctedPaddle(const PaddleSignal& current, const TimeRecord& target,
                             const TimeRecord& computed, const WavemakerFitSettings& s) {
    const double dt = step(current.t);
    const std::size_t n = current.t.size();
    const std::vector<double> goal = resampleUniform(target.t, target.y, current.t.front(), dt, n);
    const std::vector<double> got = resampleUniform(computed.t, computed.y, current.t.front(), dt, n);
    // Only where the run has a record: a shorter run corrects its own stretch.
    const double end = std::min(current.t.back(), computed.t.back());
    const std::vector<double> w = taperWeights(current.t, s.taper, end);
    std::vector<double> error(n);
    for (std::size_t i = 0; i < n; ++i) error[i] = w[i] * (goal[i] - got[i]);
    const std::vector<double> dX = pistonDisplacement(error, dt, s.depth, s.distance, s.band, s.g);
    std::vector<double> X = current.X;
    // The correction is tapered like the error; beyond the run's end X stays as it was.
    for (std::size_t i = 0; i < n; ++i) X[i] += s.relaxation * w[i] * dX[i];
    return signalFor(current.t, std::move(X), dt, s);
}

RecordMismatch compareRecords(const TimeRecord& target, const TimeRecord& computed, double from,
                              double to) {
    RecordMismatch m;
    const TimeRecord u = uniformRecord(target);
    const std::vector<double> c =
        resampleUniform(computed.t, computed.y, u.t.front(), step(u.t), u.t.size());
    double sum = 0, sum2 = 0, err2 = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < u.t.size(); ++i) {
        if (u.t[i] < from || u.t[i] > to) continue;
        sum += u.y[i], sum2 += u.y[i] * u.y[i];
        err2 += (c[i] - u.y[i]) * (c[i] - u.y[i]);
        ++n;
    }
    if (n < 2) throw std::invalid_argument("compareRecords: fewer than two samples in the window");
    const double mean = sum / double(n), var = sum2 / double(n) - mean * mean;
    m.rmsOverStd = std::sqrt(err2 / double(n)) / std::sqrt(std::max(var, 1e-300));
    const WaveStatistics a = zeroCrossingStatistics(target.t, target.y, from, to);
    m.targetMeanHeight = a.meanHeight, m.targetWaves = a.waves;
    m.computedWaves = zeroCrossingStatistics(computed.t, computed.y, from, to).waves;
    // Each target wave's range in the computed record (on the target's uniform samples).
    double heights = 0;
    for (std::size_t w = 0; w + 1 < a.crossings.size(); ++w) {
        double hi = -1e300, lo = 1e300;
        for (std::size_t i = 0; i < u.t.size(); ++i)
            if (u.t[i] >= a.crossings[w] && u.t[i] < a.crossings[w + 1])
                hi = std::max(hi, c[i]), lo = std::min(lo, c[i]);
        if (hi >= lo) heights += hi - lo;
    }
    m.computedMeanHeight = a.waves > 0 ? heights / a.waves : 0;
    return m;
}

} // namespace nami
