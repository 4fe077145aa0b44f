#include "nami/boundaries/ActiveAbsorption.hpp"

#include "nami/physics/LinearWaves.hpp"
#include "nami/solver/RestartState.hpp"

#include <cmath>
#include <complex>
#include <iomanip>
#include <sstream>

namespace nami {

void absorptionGain(const ActiveAbsorptionSettings& s, double& gain, double& speed) {
    if (s.period <= 0) {
        gain = std::sqrt(s.g / s.depth), speed = std::sqrt(s.g * s.depth);
        return;
    }
    const double omega = 2 * M_PI / s.period, k = waveNumber(omega, s.depth, s.g);
    gain = omega / pistonTransfer(k * s.depth);
    speed = omega / k;
}

namespace {
// Bins of the window mean: 1/64 of a period, a 1 % lag at most.
constexpr int meanWindowBins = 64;

// The gauge-to-face travel time gaugeOffset / c less what the low-pass filter's lag takes up.
double gaugeDelay(const ActiveAbsorptionSettings& s, double speed) {
    return std::max(0.0, s.gaugeOffset / speed - s.filterTime);
}
} // namespace

double absorberReflection(const ActiveAbsorptionSettings& s, double omega) {
    double gain, speed;
    absorptionGain(s, gain, speed);
    const double delay = gaugeDelay(s, speed);
    const double k = waveNumber(omega, s.depth, s.g), kd = k * s.gaugeOffset;
    const double r = gain * pistonTransfer(k * s.depth) / omega;
    // e^{-i omega t} convention: a delay tau is e^{i omega tau}, the low-pass 1/(1 - i omega tf).
    const std::complex<double> i(0, 1);
    // Less the mean taken out: over the window (ending, on average, half a bin back) or the
    // running mean; the drift term makes the velocity's share -i w / (-i w + 1/driftTime).
    std::complex<double> mean;
    if (s.meanWindow > 0) {
        const double W = s.meanWindow, lag = 0.5 * W / meanWindowBins;
        mean = std::exp(i * (omega * lag)) * (std::exp(i * (omega * W)) - 1.0) / (i * (omega * W));
    } else {
        mean = 1.0 / (1.0 - i * (omega * s.driftTime));
    }
    const std::complex<double> drift = 1.0 / (1.0 + i / (omega * s.driftTime));
    const std::complex<double> F = r * std::exp(i * (omega * delay)) /
                                   (1.0 - i * (omega * s.filterTime)) * (1.0 - mean) * drift;
    return std::abs(1.0 - F * std::exp(-i * kd)) / std::abs(1.0 + F * std::exp(i * kd));
}

bool readActiveAbsorption(const Dictionary& wm, double defaultOffset, double defaultPeriod,
                          bool periodic, ActiveAbsorptionSettings& s) {
    if (!wm.found("activeAbsorption")) return false;
    s.gaugeOffset = defaultOffset;
    s.period = defaultPeriod;
    if (defaultPeriod > 0) s.driftTime = std::max(5.0, 8 * defaultPeriod);
    s.meanWindow = periodic ? defaultPeriod : 0;
    const Dictionary* d = wm.findDict("activeAbsorption");
    if (d) {
        d->checkKeywords({"gaugeOffset", "driftTime", "filterTime", "period", "meanWindow"});
        s.gaugeOffset = d->getPositiveOrDefault("gaugeOffset", defaultOffset);
        s.driftTime = d->getPositiveOrDefault("driftTime", s.driftTime);
        s.period = d->getNonNegativeOrDefault("period", defaultPeriod);
        s.meanWindow = d->getNonNegativeOrDefault("meanWindow", s.meanWindow);
        if (s.meanWindow > 0 && s.meanWindow < s.period)
            d->fail("meanWindow", "must be 0 (a running mean over driftTime) or at least the "
                                  "period " +
                                      std::to_string(s.period) +
                                      " s: a shorter window takes the waves themselves out of "
                                      "the correction");
        if (s.gaugeOffset > s.depth)
            d->fail("gaugeOffset", "puts the gauge more than a depth from the paddle, where "
                                   "the correction no longer holds");
    } else if (!wm.get<bool>("activeAbsorption")) {
        return false;
    }
    double gain, speed;
    absorptionGain(s, gain, speed);
    const double travel = s.gaugeOffset / speed;
    s.filterTime = d ? d->getNonNegativeOrDefault("filterTime", 0.5 * travel) : 0.5 * travel;
    if (d && s.filterTime > travel)
        d->fail("filterTime", "must not exceed the gauge-to-face travel time " +
                                  std::to_string(travel) + " s (gaugeOffset / c)");
    return true;
}

namespace {

GaugeSettings absorberGauge(const ActiveAbsorptionSettings& s, double dx) {
    GaugeSettings g;
    g.zMin = s.stillWaterLevel - 0.7 * s.depth; // deeper than any trough the paddle makes
    g.zMax = s.stillWaterLevel + s.depth;
    g.dz = dx / 4;
    g.stillWaterLevel = s.stillWaterLevel;
    return g;
}

} // namespace

ActiveAbsorption::ActiveAbsorption(ActiveAbsorptionSettings settings, Kernel kernel, double rho0,
                                   double dx)
    : s_(settings), gauge_(absorberGauge(settings, dx), kernel, rho0) {
    absorptionGain(s_, gain_, speed_);
    delay_ = gaugeDelay(s_, speed_);
    if (s_.meanWindow > 0) windowMean_ = WindowMean(s_.meanWindow, meanWindowBins);
}

double ActiveAbsorption::delayedMeasurement(double t) const {
    if (history_.empty()) return 0;
    if (t <= history_.front().first) return history_.front().second;
    for (std::size_t k = history_.size() - 1; k > 0; --k) { // newest first: t is near the end
        const auto& [t0, e0] = history_[k - 1];
        const auto& [t1, e1] = history_[k];
        if (t >= t0) return e0 + (e1 - e0) * (t - t0) / (t1 - t0);
    }
    return history_.front().second;
}

void ActiveAbsorption::update(const Particles& pa, double t, double faceX,
                              const PaddleMotion& target) {
    const double dt = started_ ? t - time_ : 0;
    xc_ = displacement(t);
    time_ = t;
    const double eta = gauge_.elevation(pa, faceX + s_.gaugeOffset, gauge_.settings().zMin);
    filtered_ = !started_ || s_.filterTime <= 0
                    ? eta
                    : filtered_ + (1 - std::exp(-dt / s_.filterTime)) * (eta - filtered_);
    history_.push_back({t, filtered_});
    while (history_.size() > 2 && history_[1].first <= t - delay_) history_.pop_front();
    const double difference = delayedMeasurement(t - delay_) - target.targetElevation(t);
    meanDifference_ = s_.meanWindow > 0 ? windowMean_.add(t, difference)
                                        : meanDifference_ + (1 - std::exp(-dt / s_.driftTime)) *
                                                                (difference - meanDifference_);
    const double u = -gain_ * (difference - meanDifference_) - xc_ / s_.driftTime;
    ac_ = dt > 0 ? (u - uc_) / dt : 0;
    uc_ = u;
    started_ = true;
}

std::string ActiveAbsorption::describe() const {
    std::ostringstream s;
    s << "active absorption: gain " << gain_ << " 1/s ("
      << (s_.period > 0 ? "omega/m1(kh) at T " + std::to_string(s_.period) + " s"
                        : std::string("shallow water, sqrt(g/h)"))
      << "), gauge " << s_.gaugeOffset << " m in front of the paddle (filter " << s_.filterTime
      << " s + delay " << delay_ << " s), the mean ";
    if (s_.meanWindow > 0)
        s << "over the last " << s_.meanWindow << " s";
    else
        s << "running over the drift time";
    s << " not absorbed, drift time " << s_.driftTime << " s";
    if (s_.period > 0) {
        const double w = 2 * M_PI / s_.period;
        s << "; it reflects, by linear theory, " << std::setprecision(2);
        for (double n : {0.5, 1.0, 1.5, 2.0, 3.0})
            s << (n > 0.5 ? " / " : "") << 100 * absorberReflection(s_, n * w);
        s << " % at 0.5 / 1 / 1.5 / 2 / 3 times the tuning frequency";
    }
    return s.str();
}

std::string ActiveAbsorption::stateEntries() const {
    std::ostringstream s;
    s << "time " << exactNumber(time_) << ";\ndisplacement " << exactNumber(xc_)
      << ";\nvelocity " << exactNumber(uc_) << ";\nacceleration " << exactNumber(ac_)
      << ";\nfiltered " << exactNumber(filtered_) << ";\nmeanDifference "
      << exactNumber(meanDifference_) << ";\nhistory (";
    for (const auto& [t, e] : history_)
        s << " " << exactNumber(t) << " " << exactNumber(e);
    s << " );\n";
    if (s_.meanWindow > 0) s << windowMean_.stateEntry("windowMean");
    return s.str();
}

void ActiveAbsorption::restoreState(const Dictionary& d) {
    d.checkKeywords({"time", "displacement", "velocity", "acceleration", "filtered",
                     "meanDifference", "history", "windowMean"});
    time_ = d.get<double>("time");
    xc_ = d.get<double>("displacement");
    uc_ = d.get<double>("velocity");
    ac_ = d.get<double>("acceleration");
    filtered_ = d.get<double>("filtered");
    meanDifference_ = d.get<double>("meanDifference");
    started_ = true;
    const std::vector<double> h = d.get<std::vector<double>>("history");
    if (h.size() % 2) d.fail("history", "needs pairs 't eta'");
    history_.clear();
    for (std::size_t k = 0; k + 1 < h.size(); k += 2) history_.push_back({h[k], h[k + 1]});
    // A state saved without the window (a running mean) starts the window afresh.
    if (s_.meanWindow > 0 && d.found("windowMean")) windowMean_.restoreState(d, "windowMean");
}

} // namespace nami
