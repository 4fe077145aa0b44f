#pragma once
// ParticleSnapshot: a compact copy of a particle set, kept as the last good state that an
// unstable run writes when it stops. Positions stay in double (a flume's metres need it);
// velocity, density, pressure and mass are kept in float (7 significant digits: a usable
// state to look at or restart from, 45 bytes per particle instead of 68).
#include "nami/particles/Particles.hpp"

#include <cstdint>
#include <vector>

namespace nami {

class ParticleSnapshot {
public:
    ParticleSnapshot() = default;
    explicit ParticleSnapshot(const Particles& pa) { capture(pa); }
    void capture(const Particles& pa); // reuses its storage
    Particles restore() const;
    std::size_t size() const { return x_.size(); }

private:
    std::vector<double> x_, z_;
    std::vector<float> vx_, vz_, rho_, p_, m_;
    std::vector<std::int8_t> type_;
    std::vector<std::int64_t> id_;
};

} // namespace nami
