#pragma once
// WavemakerFit: the piston motion that reproduces a target surface-elevation record at a
// gauge (a laboratory or field record, or one computed elsewhere), as in the paper, where
// the virtual wavemaker is steered so that the computed level at gauge 1 follows the
// measured one.
//   First guess: linear piston theory per frequency component (PistonSpectrum), with the
//   propagation phase over the paddle-to-gauge distance; components outside the band are
//   not generated (long bound waves below it, bound harmonics above it: a linear paddle
//   would make them as free waves). The record is tapered in and out (taper seconds) so
//   that the paddle starts from rest.
//   Correction: after a run, X <- X + r L^-1 (eta_target - eta_computed), L^-1 the same
//   linear inverse; this removes, iteration by iteration, what linear theory misses (the
//   SPH flume's own dispersion and damping, non-linearity); r <= 1 (relaxation) damps
//   the overshoot where the flume responds more strongly than linear theory says.
#include "nami/physics/PistonSpectrum.hpp"

#include <vector>

namespace nami {

struct TimeRecord {
    std::vector<double> t, y;
};

struct WavemakerFitSettings {
    double depth = 0;    // still-water depth at the paddle [m]
    double distance = 0; // paddle face to gauge [m]
    FrequencyBand band;  // components the paddle generates [Hz]
    double taper = 0;    // cosine taper at both ends of the record [s]
    double relaxation = 1; // fraction of the linear correction applied per iteration
    double g = 9.81;
};

// The paddle file's content: times, displacement X, and the linear elevation X makes at
// the paddle face (what active absorption compares the measured level with).
struct PaddleSignal {
    std::vector<double> t, X, etaPaddle;
};

// The record on a uniform step (its mean step), from its first to its last time.
TimeRecord uniformRecord(const TimeRecord& record);

PaddleSignal firstGuessPaddle(const TimeRecord& target, const WavemakerFitSettings& settings);

// 'current' the signal that was run, 'computed' the gauge record it gave.
PaddleSignal correctedPaddle(const PaddleSignal& current, const TimeRecord& target,
                             const TimeRecord& computed, const WavemakerFitSettings& settings);

// How well a computed record follows the target over from <= t <= to: RMS of the
// difference over the target's standard deviation, and the mean heights of the target's
// waves (zero-up-crossing) in both records: the computed record's height of each target
// wave is its crest-to-trough range between that wave's crossings. Wave by wave, so that
// a ripple that crosses the mean level once more in the computed record (at a wave
// group's node, where the waves are small) does not split a wave and pull the mean down.
// computedWaves counts the computed record's own zero-up-crossing waves, for reference.
struct RecordMismatch {
    double rmsOverStd = 0, targetMeanHeight = 0, computedMeanHeight = 0;
    int targetWaves = 0, computedWaves = 0;
    double heightError() const { return computedMeanHeight / targetMeanHeight - 1; }
};
RecordMismatch compareRecords(const TimeRecord& target, const TimeRecord& computed, double from,
                              double to);

} // namespace nami
