#pragma once
// The precision of the pair passes' arithmetic, S (double or float: sphSchemes precision),
// and how the passes (solver/Interactions.hpp) read the particles and keep their sums in it.
#include "nami/particles/Particles.hpp"
#include "nami/physics/TaitEos.hpp"

#include <cstddef>
#include <type_traits>
#include <vector>

namespace nami {

// In single precision (FloatLanes: eight floats a block) the passes take:
// - separations r_a - r_b from the double positions, the difference rounded once
//   (differenceLanes: exact whatever the coordinates' size);
// - densities as rho - rho0 (the differences rho_b - rho_a of the density diffusion and the
//   density gradient keep their digits: rho to 1e-7 of 1000 would leave 6e-5 kg/m3);
// - everything else (velocities, masses, pressures, volumes, the kernel) rounded to float,
//   relative error 6e-8 a term, far below the method's own discretisation error (Sum_b V_b
//   grad W_ab, 0 on a lattice, is of order 1 / h among disordered particles);
// - each particle's own sums in float lanes, added in double at its end; the sums for the
//   later particles in float arrays (a few tens of terms each).
// Positions, velocities, densities and the time integration stay double.
// The particles' state as a pass reads it in S: velocities, masses and densities (as
// rho - rhoRef, rhoRef = rho0 in single precision, 0 in double); in double precision the
// fields themselves, in single the copies in the pass's factors f (sized here, each
// particle's filled by fill(a) in the pass's first loop).
template <class S> struct StateInPrecision {
    static constexpr bool single = std::is_same_v<S, float>;
    const Particles& pa;
    double rhoRef;
    S *vxCopy = nullptr, *vzCopy = nullptr, *mCopy = nullptr, *rhoCopy = nullptr;
    const S *vx, *vz, *m, *rho;
    template <class Factors>
    StateInPrecision(const Particles& particles, const TaitEos& eos, Factors& f)
        : pa(particles), rhoRef(single ? eos.rho0 : 0.0) {
        if constexpr (single) {
            for (std::vector<S>* copy : {&f.vx, &f.vz, &f.m, &f.rho})
                copy->resize(pa.size());
            vxCopy = f.vx.data(), vzCopy = f.vz.data(), mCopy = f.m.data(), rhoCopy = f.rho.data();
            vx = vxCopy, vz = vzCopy, m = mCopy, rho = rhoCopy;
        } else {
            vx = pa.vx.data(), vz = pa.vz.data(), m = pa.m.data(), rho = pa.rho.data();
        }
    }
    void fill(int a) const {
        if constexpr (single) {
            const std::size_t i = std::size_t(a);
            vxCopy[i] = S(pa.vx[i]), vzCopy[i] = S(pa.vz[i]);
            mCopy[i] = S(pa.m[i]), rhoCopy[i] = S(pa.rho[i] - rhoRef);
        }
    }
};
// Where the pass sums: 'out' itself in double precision, 'scratch' in single (copied into
// 'out' by the pass's last loop).
template <class S> S* sumsInPrecision(std::vector<double>& out, std::vector<S>& scratch) {
    if constexpr (std::is_same_v<S, double>) {
        return out.data();
    } else {
        scratch.resize(out.size());
        return scratch.data();
    }
}

} // namespace nami
