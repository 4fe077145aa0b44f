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
// Beyond a few harmonics the waves are a few particles long and the gauge's delay a large
// part of their period: no correction is sound there.
constexpr int maxHarmonics = 6;

// The gauge-to-face travel time gaugeOffset / c less what the low-pass filter's lag takes up.
double gaugeDelay(const ActiveAbsorptionSettings& s, double speed) {
    return std::max(0.0, s.gaugeOffset / speed - s.filterTime);
}

const std::complex<double> I(0, 1);

// (e^{i x W} - 1) / (i x W): a mean over the last W seconds, for e^{-i x t}; 1 at x = 0.
std::complex<double> windowResponse(double x, double W) {
    if (std::abs(x * W) < 1e-12) return 1.0;
    return (std::exp(I * (x * W)) - 1.0) / (I * (x * W));
}

// The loop's parts at angular frequency omega (e^{-i omega t} convention: a delay tau is
// e^{i omega tau}): 'toFace' turns a correction of the difference's gain into the absorber's
// F (the piston's m1(kh)/omega, the gauge delay, the low-pass 1/(1 - i omega tf), the drift
// term's -i omega / (-i omega + 1/driftTime)); 'mean' is the share of the mean taken out
// (over the window, ending on average half a bin back, or the running mean).
struct LoopParts {
    std::complex<double> toFace, mean;
};
LoopParts loopParts(const ActiveAbsorptionSettings& s, double omega, double delay) {
    const double k = waveNumber(omega, s.depth, s.g);
    LoopParts p;
    p.toFace = pistonTransfer(k * s.depth) / omega * std::exp(I * (omega * delay)) /
               (1.0 - I * (omega * s.filterTime)) / (1.0 + I / (omega * s.driftTime));
    p.mean = s.meanWindow > 0 ? std::exp(I * (omega * 0.5 * s.meanWindow / meanWindowBins)) *
                                    windowResponse(omega, s.meanWindow)
                              : 1.0 / (1.0 - I * (omega * s.driftTime));
    return p;
}
} // namespace

std::vector<std::complex<double>> harmonicCorrections(const ActiveAbsorptionSettings& s) {
    double gain, speed;
    absorptionGain(s, gain, speed);
    const double delay = gaugeDelay(s, speed);
    std::vector<std::complex<double>> q;
    for (int n = 1; n <= s.harmonics; ++n) {
        const double omega = 2 * M_PI * n / s.harmonicPeriod;
        const double kd = waveNumber(omega, s.depth, s.g) * s.gaugeOffset;
        const LoopParts p = loopParts(s, omega, delay);
        // F e^{-ikd} = 1 exactly: what the broadband gain G (1 - mean) leaves to be made good.
        q.push_back(std::exp(I * kd) / p.toFace - gain * (1.0 - p.mean));
    }
    return q;
}

double absorberReflection(const ActiveAbsorptionSettings& s, double omega) {
    double gain, speed;
    absorptionGain(s, gain, speed);
    const double delay = gaugeDelay(s, speed);
    const double kd = waveNumber(omega, s.depth, s.g) * s.gaugeOffset;
    const LoopParts p = loopParts(s, omega, delay);
    std::complex<double> response = gain * (1.0 - p.mean);
    // Each harmonic's correction acts on the difference's Fourier coefficient over the last
    // period (2/T times the window mean of d e^{i n w t}, half a bin late): at omega it passes
    // Q_n M(omega - n w) + conj(Q_n) M(omega + n w), M the window's response; 0 at the
    // other harmonics, Q_n at its own.
    const std::vector<std::complex<double>> q = harmonicCorrections(s);
    const double lag = 0.5 * s.harmonicPeriod / meanWindowBins;
    for (std::size_t j = 0; j < q.size(); ++j) {
        const double wn = 2 * M_PI * double(j + 1) / s.harmonicPeriod;
        response += q[j] * std::exp(I * ((omega - wn) * lag)) *
                        windowResponse(omega - wn, s.harmonicPeriod) +
                    std::conj(q[j]) * std::exp(I * ((omega + wn) * lag)) *
                        windowResponse(omega + wn, s.harmonicPeriod);
    }
    const std::complex<double> F = p.toFace * response;
    return std::abs(1.0 - F * std::exp(-I * kd)) / std::abs(1.0 + F * std::exp(I * kd));
}

bool readActiveAbsorption(const Dictionary& wm, double defaultOffset, double defaultPeriod,
                          bool periodic, ActiveAbsorptionSettings& s) {
    if (!wm.found("activeAbsorption")) return false;
    s.gaugeOffset = defaultOffset;
    s.period = defaultPeriod;
    if (defaultPeriod > 0) s.driftTime = std::max(5.0, 8 * defaultPeriod);
    s.meanWindow = periodic ? defaultPeriod : 0;
    s.harmonics = 0;
    s.harmonicPeriod = periodic ? defaultPeriod : 0;
    const Dictionary* d = wm.findDict("activeAbsorption");
    if (d) {
        d->checkKeywords(
            {"gaugeOffset", "driftTime", "filterTime", "period", "meanWindow", "harmonics"});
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
        s.harmonics = d->getOrDefault<int>("harmonics", s.harmonics);
        if (s.harmonics < 0 || s.harmonics > maxHarmonics)
            d->fail("harmonics", "must be 0 to " + std::to_string(maxHarmonics));
        if (s.harmonics > 0 && !periodic)
            d->fail("harmonics", "needs regular waves (a motion that repeats with its period): "
                                 "a record's components are not harmonics of one period");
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

// Restart entries of harmonic j's window means: harmonic1Cos, harmonic1Sin, ...
std::string harmonicKeyword(const char* part, std::size_t j) {
    return "harmonic" + std::to_string(j + 1) + part;
}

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
    harmonicGain_ = harmonicCorrections(s_);
    harmonicCos_.assign(harmonicGain_.size(), WindowMean(s_.harmonicPeriod, meanWindowBins));
    harmonicSin_ = harmonicCos_;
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
    double u = -gain_ * (difference - meanDifference_) - xc_ / s_.driftTime;
    // Each harmonic's coefficient A = a + i b over the last period (difference = a cos + b sin
    // + ...) and its correction Re[Q A e^{-i n w t}].
    for (std::size_t j = 0; j < harmonicGain_.size(); ++j) {
        const double phase = 2 * M_PI * double(j + 1) * t / s_.harmonicPeriod;
        const double c = std::cos(phase), sn = std::sin(phase);
        const std::complex<double> qa =
            harmonicGain_[j] * std::complex<double>(2 * harmonicCos_[j].add(t, difference * c),
                                                    2 * harmonicSin_[j].add(t, difference * sn));
        u -= qa.real() * c + qa.imag() * sn;
    }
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
    if (s_.harmonics > 0)
        s << ", harmonics 1-" << s_.harmonics << " of T " << s_.harmonicPeriod
          << " s corrected to the piston's gain and delay";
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
    for (std::size_t j = 0; j < harmonicGain_.size(); ++j)
        s << harmonicCos_[j].stateEntry(harmonicKeyword("Cos", j))
          << harmonicSin_[j].stateEntry(harmonicKeyword("Sin", j));
    return s.str();
}

void ActiveAbsorption::restoreState(const Dictionary& d) {
    std::vector<std::string> keywords{"time",     "displacement",   "velocity", "acceleration",
                                      "filtered", "meanDifference", "history",  "windowMean"};
    for (std::size_t j = 0; j < std::size_t(maxHarmonics); ++j) {
        keywords.push_back(harmonicKeyword("Cos", j));
        keywords.push_back(harmonicKeyword("Sin", j));
    }
    d.checkKeywords(keywords);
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
    for (std::size_t j = 0; j < harmonicGain_.size(); ++j)
        if (d.found(harmonicKeyword("Cos", j))) {
            harmonicCos_[j].restoreState(d, harmonicKeyword("Cos", j));
            harmonicSin_[j].restoreState(d, harmonicKeyword("Sin", j));
        }
}

} // namespace nami
