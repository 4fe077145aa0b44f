#include "nami/particles/ParticleSnapshot.hpp"

namespace nami {

void ParticleSnapshot::capture(const Particles& pa) {
    const std::size_t n = pa.size();
    x_.assign(pa.x.begin(), pa.x.end());
    z_.assign(pa.z.begin(), pa.z.end());
    id_.assign(pa.id.begin(), pa.id.end());
    vx_.resize(n), vz_.resize(n), rho_.resize(n), p_.resize(n), m_.resize(n), type_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        vx_[i] = float(pa.vx[i]), vz_[i] = float(pa.vz[i]);
        rho_[i] = float(pa.rho[i]), p_[i] = float(pa.p[i]), m_[i] = float(pa.m[i]);
        type_[i] = std::int8_t(pa.type[i]);
    }
}

Particles ParticleSnapshot::restore() const {
    Particles pa;
    pa.resize(size());
    for (std::size_t i = 0; i < size(); ++i) {
        pa.x[i] = x_[i], pa.z[i] = z_[i];
        pa.vx[i] = vx_[i], pa.vz[i] = vz_[i];
        pa.rho[i] = rho_[i], pa.p[i] = p_[i], pa.m[i] = m_[i];
        pa.type[i] = type_[i];
        pa.id[i] = id_[i];
    }
    return pa;
}

} // namespace nami
