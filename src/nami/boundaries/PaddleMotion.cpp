#include "nami/boundaries/PaddleMotion.hpp"

#include "nami/core/InputError.hpp"
#include "nami/io/TableReader.hpp"
#include "nami/physics/LinearWaves.hpp"
#include "nami/physics/PistonSpectrum.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace nami {

double PaddleMotion::velocity(double t) const {
    const double e = 1e-4;
    return (displacement(t + e) - displacement(t - e)) / (2 * e);
}

double PaddleMotion::acceleration(double t) const {
    const double e = 1e-4;
    return (displacement(t + e) - 2 * displacement(t) + displacement(t - e)) / (e * e);
}

void PaddleMotion::range(double t0, double t1, double& lo, double& hi) const {
    lo = hi = displacement(t0);
    for (double t = t0; t <= t1; t += 1e-3) {
        const double x = displacement(t);
        lo = std::min(lo, x), hi = std::max(hi, x);
    }
}

CubicSpline1D::CubicSpline1D(std::vector<double> t, std::vector<double> y)
    : t_(std::move(t)), y_(std::move(y)), m_(t_.size(), 0.0) {
    const std::size_t n = t_.size();
    if (n < 3) return;
    // Tridiagonal system for the second derivatives, natural ends (m = 0).
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
        const double a = h0 / 6, b = (h0 + h1) / 3, cc = h1 / 6;
        const double r = (y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0;
        const double denom = b - a * c[i - 1];
        c[i] = cc / denom;
        d[i] = (r - a * d[i - 1]) / denom;
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
        m_[i] = d[i] - c[i] * m_[i + 1];
        if (i == 1) break;
    }
}

double CubicSpline1D::operator()(double t) const {
    if (t_.empty()) return 0;
    if (t <= t_.front()) return y_.front();
    if (t >= t_.back()) return y_.back();
    const std::size_t k = std::size_t(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
    const double h = t_[k] - t_[k - 1];
    const double a = (t_[k] - t) / h, b = (t - t_[k - 1]) / h;
    return a * y_[k - 1] + b * y_[k] +
           ((a * a * a - a) * m_[k - 1] + (b * b * b - b) * m_[k]) * h * h / 6;
}

namespace {

class RegularPaddle : public PaddleMotion {
public:
    RegularPaddle(double H, double T, double depth, double rampPeriods, bool secondOrder,
                  double phase, double stopTime)
        : H_(H), T_(T), depth_(depth), omega_(2 * M_PI / T), phase_(phase), ramp_(rampPeriods * T),
          stop_(stopTime) {
        k_ = waveNumber(omega_, depth);
        stroke_ = H / pistonTransfer(k_ * depth);
        s2_ = secondOrder ? madsenSecondOrderAmplitude(H, depth, k_) : 0;
        a2_ = stokesSecondHarmonicAmplitude(H, depth, k_);
    }
    // Smooth start over the ramp, and after stopTime the same smooth end.
    double ramp(double t) const {
        const double up = t < ramp_ ? 0.5 * (1 - std::cos(M_PI * t / ramp_)) : 1.0;
        if (t <= stop_) return up;
        return t >= stop_ + ramp_ ? 0.0 : up * 0.5 * (1 + std::cos(M_PI * (t - stop_) / ramp_));
    }
    double displacement(double t) const override {
        if (t <= 0) return 0;
        const double th = omega_ * t + phase_;
        return ramp(t) * (0.5 * stroke_ * std::sin(th) + s2_ * std::sin(2 * th));
    }
    // X = S/2 sin(theta) makes eta = H/2 cos(theta - k x); plus its bound second harmonic.
    double targetElevation(double t) const override {
        if (t <= 0) return 0;
        const double th = omega_ * t + phase_, r = ramp(t);
        return r * 0.5 * H_ * std::cos(th) + r * r * a2_ * std::cos(2 * th);
    }
    double period() const override { return T_; }
    bool periodic() const override { return true; }
    std::string describe() const override {
        std::ostringstream s;
        s << "regular piston waves: H " << H_ << " m, T " << T_ << " s, depth " << depth_
          << " m, wavelength " << 2 * M_PI / k_ << " m (kh " << k_ * depth_ << "), stroke S "
          << stroke_ << " m, second-order amplitude " << s2_ << " m, ramp " << ramp_ << " s";
        if (stop_ < 1e300) s << ", stops at " << stop_ << " s";
        return s.str();
    }

private:
    double H_, T_, depth_, omega_, phase_, ramp_, stop_, k_ = 0, stroke_ = 0, s2_ = 0, a2_ = 0;
};

class TimeSeriesPaddle : public PaddleMotion {
public:
    TimeSeriesPaddle(CubicSpline1D x, CubicSpline1D eta, std::string file, bool etaGiven)
        : x_(std::move(x)), eta_(std::move(eta)), file_(std::move(file)), etaGiven_(etaGiven) {
        const double t0 = x_.front(), t1 = x_.back(), dt = std::min(0.01, (t1 - t0) / 64);
        std::vector<double> X;
        for (double t = t0; t <= t1; t += dt)
            X.push_back(x_(t));
        const double fp = X.size() >= 4 ? peakFrequency(X, dt) : 0;
        period_ = fp > 0 ? 1 / fp : 0;
    }
    double period() const override { return period_; }
    double recordEnd() const override { return x_.back(); }
    double displacement(double t) const override { return x_(t); }
    double targetElevation(double t) const override { return eta_(t); }
    std::string describe() const override {
        std::ostringstream s;
        s << "paddle displacement from '" << file_ << "' (" << x_.front() << " to " << x_.back()
          << " s, natural cubic spline; target elevation at the paddle "
          << (etaGiven_ ? "from its third column" : "by linear theory") << ")";
        return s.str();
    }

private:
    CubicSpline1D x_, eta_;
    std::string file_;
    bool etaGiven_;
    double period_ = 0;
};

// The elevation linear theory expects at the paddle face for the spline X(t): X sampled
// every 0.01 s (or finer for a short record), transformed per frequency.
CubicSpline1D linearTargetElevation(const CubicSpline1D& X, double depth) {
    const double t0 = X.front(), t1 = X.back();
    const double dt = std::min(0.01, (t1 - t0) / 64);
    const std::size_t n = std::size_t((t1 - t0) / dt) + 1;
    std::vector<double> t(n), x(n);
    for (std::size_t i = 0; i < n; ++i)
        t[i] = t0 + double(i) * dt, x[i] = X(t[i]) - X(t0);
    return CubicSpline1D(t, pistonElevation(x, dt, depth, 0.0, FrequencyBand{}));
}

std::unique_ptr<PaddleMotion> readTimeSeries(const Dictionary& d, double depth,
                                             const std::string& caseDir) {
    const std::string name = d.get<std::string>("file");
    const std::string quantity =
        d.getChoiceOrDefault("quantity", {"displacement", "velocity"}, "displacement");
    const std::string path = name.size() && name[0] == '/' ? name : caseDir + "/constant/" + name;
    std::ifstream in(path);
    if (!in) d.fail("file", "names '" + path + "', which cannot be opened");
    const Table table = readTable(in, path, FirstColumn::Time);
    if (table.columns.size() != 2 && table.columns.size() != 3)
        throw InputError(path + ": expected two columns 't X' (or 't U'), or three 't X eta'");
    std::vector<double> t = table.columns[0], y = table.columns[1]; // (times increase: readTable)
    if (t.size() < 2) throw InputError(path + ": needs at least two rows 't X'");
    if (quantity == "velocity") { // integrate to a displacement (trapezoid), then spline it
        std::vector<double> x(t.size(), 0.0);
        for (std::size_t k = 1; k < t.size(); ++k)
            x[k] = x[k - 1] + 0.5 * (y[k] + y[k - 1]) * (t[k] - t[k - 1]);
        y = x;
    }
    CubicSpline1D X(t, y);
    const bool etaGiven = table.columns.size() == 3;
    CubicSpline1D eta =
        etaGiven ? CubicSpline1D(t, table.columns[2]) : linearTargetElevation(X, depth);
    return std::make_unique<TimeSeriesPaddle>(std::move(X), std::move(eta), path, etaGiven);
}

} // namespace

std::unique_ptr<PaddleMotion> readPaddleMotion(const Dictionary& d, double depth,
                                               const std::string& caseDir) {
    const std::string type = d.getChoice("type", {"regular", "timeSeries"});
    if (type == "timeSeries") {
        d.checkKeywords(
            {"type", "file", "quantity", "depth", "activeAbsorption", "volumeCompensation"});
        return readTimeSeries(d, d.getPositiveOrDefault("depth", depth), caseDir);
    }
    d.checkKeywords({"type", "waveHeight", "wavePeriod", "depth", "rampPeriods", "secondOrder",
                     "phase", "stopTime", "activeAbsorption", "volumeCompensation"});
    const double H = d.getPositive("waveHeight");
    const double T = d.getPositive("wavePeriod");
    const double h = d.getPositiveOrDefault("depth", depth);
    if (H >= 0.78 * h) d.fail("waveHeight", "is beyond the depth-limited breaking height 0.78 h");
    return std::make_unique<RegularPaddle>(H, T, h, d.getNonNegativeOrDefault("rampPeriods", 2.0),
                                           d.getOrDefault<bool>("secondOrder", false),
                                           d.getOrDefault<double>("phase", 0.0),
                                           d.getPositiveOrDefault("stopTime", 1e300));
}

} // namespace nami
