#pragma once
// ActiveAbsorption: the piston absorbs the waves that come back to it (reflected by a
// seawall, say) instead of re-reflecting them, as the AWAS systems of laboratory paddles
// do. Linear shallow-water theory: a wave of elevation eta_R travelling toward the paddle
// moves the water at u = -sqrt(g/h) eta_R, and a paddle that moves with it does not
// reflect it. So the paddle's velocity is corrected by
//     U_c(t) = -G [eta_measured(t) - eta_target(t)] - X_c(t) / driftTime,
// with G = sqrt(g/h) in shallow water. Beyond it the piston's own transfer function says
// G = omega / m1(kh) (Biesel; = sqrt(g/h) as kh -> 0): the gain is tuned to the waves'
// period (the regular waves', or the record's peak), where a shallow-water gain would be
// 13 % too high at kh = 1 and reflect 6 % by that alone. 'period 0' gives sqrt(g/h).
// where eta_target is the elevation the paddle's own motion is meant to make at its face
// (PaddleMotion::targetElevation) and X_c the correction's accumulated displacement,
// relaxed so that the paddle does not drift off (with set-down, mean flow, ...).
// The level is measured by a surface gauge that moves with the paddle, gaugeOffset in front
// of its face (outside the wall's kernel support, where the sampled fraction is sound).
// A wave travelling toward the paddle passes that gauge gaugeOffset/c earlier than the face
// (c the phase speed at the tuning period, sqrt(g h) untuned): the record is delayed by that time,
// partly by a first-order low-pass filter (time constant filterTime, whose lag at low frequency
// equals it) that keeps particle-scale jitter of the sampled level out of the paddle's
// acceleration, the rest by a short history buffer. The slowly varying part of the difference is
// not absorbed: a bias of the sampled level, or the mean level of the waves (set-down; in the
// partly standing wave in front of a seawall a second-order mean that varies by millimetres along
// the flume) is no wave to absorb, and a paddle that answered it would change the closed flume's
// volume, hence its level. For regular waves that part is the difference's mean over the last wave
// period (meanWindow; WindowMean): exactly nothing at the waves' frequency and its harmonics, so
// they are absorbed with no phase error from it, and a held offset b moves the paddle by only
// G b T / 2 for one period. Otherwise (a record) it is a running mean over driftTime, whose
// phase at the waves' frequency is 1/(omega driftTime) (2 % at 8 periods) and under which a
// held offset moves the paddle by up to G b driftTime / e, returning over a few driftTimes;
// in a short closed flume the paddle's own effect on the level slows that return to
// minutes (measured: the flare seawall's paddle 6 cm back for 40 s).
// One gain and one delay are right at one frequency only. For regular waves, 'harmonics n'
// gives the harmonics 1..n of the difference, taken over the last period, what makes the
// correction exact there (harmonicCorrections): the free second and third harmonics that a
// seawall sends back (12 % and 64 % re-reflected in the seawall tutorials at dx 0.02) are
// then absorbed too. Off by default: between the harmonics it reflects more (1.5 f: 26 %
// against 15 %), and in the seawall tutorials it changed neither q nor the slow swing of
// the incident wave (README of tutorials/flareSeawall).
//   wavemaker { ...; activeAbsorption yes; }
//   wavemaker { ...; activeAbsorption { gaugeOffset 0.1; driftTime 12.8; filterTime 0.03;
//   period 1.6; meanWindow 1.6; harmonics 3; } }
#include "nami/boundaries/PaddleMotion.hpp"
#include "nami/boundaries/WindowMean.hpp"
#include "nami/dictionary/Dictionary.hpp"
#include "nami/measurement/SurfaceGauges.hpp"

#include <complex>
#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace nami {

struct ActiveAbsorptionSettings {
    double depth = 0;           // still-water depth at the paddle [m]
    double stillWaterLevel = 0; // z of the still surface [m]
    double gaugeOffset = 0;     // gauge distance in front of the paddle face [m]
    double driftTime = 10;      // [s]; default 8 wave periods (at least 5 s)
    double filterTime = 0;      // [s]; <= the gauge-to-face travel time, default half of it
    double period = 0;          // tuning period [s]; 0: shallow water
    double meanWindow = 0;      // [s]; window of the mean taken out; 0: running mean over driftTime
    int harmonics = 0; // harmonics 1..n of harmonicPeriod corrected (regular waves; 0: none)
    double harmonicPeriod = 0; // the waves' period [s]
    double g = 9.81;
};

// From 'activeAbsorption yes|no' or '{ gaugeOffset; driftTime; filterTime; period;
// meanWindow; harmonics; }' in 'wavemaker'; 'defaultOffset' and 'defaultPeriod' (the
// motion's) are used when not given; meanWindow defaults to the period when the motion is
// 'periodic' (regular waves), else to 0; harmonics to 0 (harmonicPeriod is the periodic
// motion's period). False when it is off or absent. settings.depth and g must be set before.
bool readActiveAbsorption(const Dictionary& wavemaker, double defaultOffset, double defaultPeriod,
                          bool periodic, ActiveAbsorptionSettings& settings);

// Gain G [1/s] and phase speed c [m/s] of the correction for the settings' period and depth.
void absorptionGain(const ActiveAbsorptionSettings& settings, double& gain, double& speed);

// The absorber's own reflection coefficient for a wave of angular frequency omega coming
// in, by linear theory: the gauge d = gaugeOffset in front of the face sees the incoming
// wave d/c(omega) before the face and the outgoing one d/c(omega) after it; the correction
// -G F eta_gauge (F the filter and the delay update() applies, both tuned to the period's
// c) makes, through the piston, the outgoing wave G eta m1(kh)/omega. With r = G m1(kh) /
// omega, R = |1 - r F e^{-ikd}| / |1 + r F e^{ikd}|: nearly 0 at the tuning frequency,
// where the gain is exact and the delay nearly so (0.2 % with the tutorials' settings: the
// low-pass is not quite a delay), growing away from it (the gain off by r, the delay by
// d/c(omega) - d/c): 4.5 / 4.5 / 12 / 64 % at 0.5 / 1.5 / 2 / 3 times it in the tutorials'
// seawall flume. The mean taken out (over meanWindow, or the running mean) and the drift
// term are in it; left out: the evanescent modes at the paddle.
double absorberReflection(const ActiveAbsorptionSettings& settings, double omega);

// Regular waves' harmonics n = 1..harmonics: the broadband correction's gain and delay are
// those of the tuning period, right at the first harmonic only; the second's waves are
// slower (the gauge-to-face delay too short) and the third's need 1.5 times the gain
// (m1 -> 2 in deep water), so they come back 12 % and 64 % in the seawall tutorials at
// dx 0.02. Q_n is what each harmonic's Fourier coefficient over the last period (of the
// same difference) adds to the gain so that F e^{-ikd} = 1 there: by linear theory no
// reflection at n f (the drift term's too), the window's sidelobes changing it between them.
std::vector<std::complex<double>> harmonicCorrections(const ActiveAbsorptionSettings& settings);

class ActiveAbsorption {
public:
    ActiveAbsorption(ActiveAbsorptionSettings settings, Kernel kernel, double rho0, double dx);

    // After a step to time t (the correction's displacement advanced over it): measure the
    // level in front of the face (x of the paddle's front particles) and set the
    // correction velocity for the next step.
    void update(const Particles& particles, double t, double faceX, const PaddleMotion& target);

    // The correction at time t >= the last update's (velocity held over the step).
    double displacement(double t) const { return xc_ + (t - time_) * uc_; }
    double velocity() const { return uc_; }
    double acceleration() const { return ac_; }
    std::string describe() const;

    // Restart state: entries for uniform/time and their reading back (exact).
    std::string stateEntries() const;
    void restoreState(const Dictionary& state);

private:
    ActiveAbsorptionSettings s_;
    SurfaceGauges gauge_;
    double gain_ = 0, speed_ = 0, delay_ = 0; // G [1/s], c [m/s]; gaugeOffset / c - filterTime [s]
    double time_ = 0, xc_ = 0, uc_ = 0, ac_ = 0;
    double filtered_ = 0, meanDifference_ = 0; // low-passed level; mean of the difference
    WindowMean windowMean_;                    // when meanWindow > 0
    std::vector<std::complex<double>> harmonicGain_;    // Q_n
    std::vector<WindowMean> harmonicCos_, harmonicSin_; // means of difference x cos / sin(n w t)
    bool started_ = false;
    std::deque<std::pair<double, double>> history_; // (t, filtered eta), the last 'delay_'
    double delayedMeasurement(double t) const;
};

} // namespace nami
