#pragma once
// VolumeCompensation: the paddle makes good the water that overtops the seawall and leaves
// the computation. A short numerical flume loses that water from its own few metres (the
// 6 m seawall flumes lose 11-14 % of theirs in 60 s), its level falls and the overtopping
// rate with it; a laboratory flume is long enough for its level to stay, the overtopping
// fed by a slow mean current toward the wall. The piston, which spans the depth h, displaces h of water
// per metre it travels, so the paddle's mean position follows
//     D(t) = V(t) / h        (V the volume per metre width removed up to t)
// and moves at the mean overtopping rate over h: the current a long flume carries.
// V grows in steps (particle by particle, in bursts once a wave); the drift follows it as
// a critically damped second-order system with time constant responseTime (default the
// wave period), so the paddle's velocity and acceleration stay smooth (a step dV gives a
// peak acceleration of dV / (h tau^2), ~1e-4 m/s^2 for one particle at dx 0.02 m).
//   wavemaker { ...; volumeCompensation yes; }
//   wavemaker { ...; volumeCompensation { responseTime 1.6; } }
// Its state is restart state; a restart from a state written without it starts with no
// drift and compensates only what is removed from then on.
#include "nami/dictionary/Dictionary.hpp"

#include <string>

namespace nami {

struct VolumeCompensationSettings {
    double depth = 0;        // still-water depth at the paddle [m]
    double responseTime = 1; // tau [s]
};

// From 'volumeCompensation yes|no' or '{ responseTime; }' in 'wavemaker'; defaultResponse
// (the motion's period) when not given. False when it is off or absent.
bool readVolumeCompensation(const Dictionary& wavemaker, double defaultResponse,
                            VolumeCompensationSettings& settings);

class VolumeCompensation {
public:
    explicit VolumeCompensation(VolumeCompensationSettings settings);

    // Water removed from the computation [m^3 per metre width].
    void addVolume(double volume) { volume_ += volume; }
    // The drift advanced exactly (the follower's closed-form solution) to time t >= the
    // last; the target D held over the step.
    void advance(double t);

    // The drift at time t >= the last advance's (its velocity held over the step).
    double displacement(double t) const { return x_ + (t - time_) * v_; }
    double velocity() const { return v_; }
    double acceleration() const;
    double volume() const { return volume_; }
    double target() const { return volume_ / s_.depth; }
    std::string describe() const;

    // Restart state: entries for uniform/time and their reading back (exact).
    std::string stateEntries() const;
    void restoreState(const Dictionary& state);

private:
    VolumeCompensationSettings s_;
    double time_ = 0, x_ = 0, v_ = 0, volume_ = 0;
    bool started_ = false;
};

} // namespace nami
