#include "nami/boundaries/VolumeCompensation.hpp"

#include "nami/solver/RestartState.hpp"

#include <cmath>
#include <sstream>

namespace nami {

bool readVolumeCompensation(const Dictionary& wm, double defaultResponse,
                            VolumeCompensationSettings& s) {
    if (!wm.found("volumeCompensation")) return false;
    s.responseTime = defaultResponse > 0 ? defaultResponse : 1.0;
    if (const Dictionary* d = wm.findDict("volumeCompensation")) {
        d->checkKeywords({"responseTime"});
        s.responseTime = d->getPositiveOrDefault("responseTime", s.responseTime);
        return true;
    }
    return wm.get<bool>("volumeCompensation");
}

VolumeCompensation::VolumeCompensation(VolumeCompensationSettings settings) : s_(settings) {}

// x'' = (D - x) / tau^2 - 2 x' / tau with D constant over the step: with e = x - D,
//   e(t) = (e0 + (v0 + e0 / tau) t) exp(-t / tau),
//   v(t) = (v0 - (v0 + e0 / tau) t / tau) exp(-t / tau).
void VolumeCompensation::advance(double t) {
    if (!started_) {
        time_ = t, started_ = true;
        return;
    }
    const double dt = t - time_, tau = s_.responseTime, D = target();
    const double e0 = x_ - D, c = v_ + e0 / tau, decay = std::exp(-dt / tau);
    x_ = D + (e0 + c * dt) * decay;
    v_ = (v_ - c * dt / tau) * decay;
    time_ = t;
}

double VolumeCompensation::acceleration() const {
    const double tau = s_.responseTime;
    return (target() - x_) / (tau * tau) - 2 * v_ / tau;
}

std::string VolumeCompensation::describe() const {
    std::ostringstream s;
    s << "volume compensation: the paddle drifts forward by the removed (overtopped) volume / "
      << s_.depth << " m, response time " << s_.responseTime << " s";
    return s.str();
}

std::string VolumeCompensation::stateEntries() const {
    std::ostringstream s;
    s << "time " << exactNumber(time_) << ";\ndisplacement " << exactNumber(x_)
      << ";\nvelocity " << exactNumber(v_) << ";\nvolume " << exactNumber(volume_) << ";\n";
    return s.str();
}

void VolumeCompensation::restoreState(const Dictionary& d) {
    d.checkKeywords({"time", "displacement", "velocity", "volume"});
    time_ = d.get<double>("time");
    x_ = d.get<double>("displacement");
    v_ = d.get<double>("velocity");
    volume_ = d.getNonNegative("volume");
    started_ = true;
}

} // namespace nami
