#pragma once
// PassFactors: the per-particle inputs of the two pair passes, computed once per pass from
// the particles' state (O(N), not O(pairs)), either in a loop of their own (update()) or,
// prepared, in the pass's own first loop over the particles (prepare(), then fill() per
// particle: computeAcceleration, computeDensityRate), one loop over the particles fewer.
#include "nami/neighbours/CellStencil.hpp"
#include "nami/particles/Particles.hpp"
#include "nami/physics/TaitEos.hpp"

#include <vector>

namespace nami {

// Per-particle inputs of the pair loops, computed once per pass (O(N), not O(pairs)):
// volume m / rho, p / rho^2, c.
// The momentum pass's per-particle sums besides the acceleration's own: the smallest r^2 to a
// wall particle, and the density gradient's (delta-SPH only); the pressure each particle
// brings to its pairs. In single precision also the pass's copies of the particles' state and
// its sums (see StateInPrecision). S: the passes' precision.
template <class S> struct ParticleFactorsOf {
    std::vector<S> volume, pOverRho2, soundSpeed;
    std::vector<S> pairPressure, nearestWall;
    std::vector<S> gradientSums[5];            // bxx, bxz, bzz, sx, sz (DensityGradientSums)
    std::vector<S> vx, vz, rho, m, sumX, sumZ; // (single precision only)
    // (each thread over its particleRange of 'cells')
    void update(const Particles& pa, const TaitEos& eos, bool needSoundSpeed,
                const CellStencil* cells = nullptr) {
        prepare(pa, eos, needSoundSpeed);
        forEachParticle(cells, int(pa.size()), [&](int a) { fill(pa, a); });
        pending = nullptr;
    }
    // The same left to the pass's first loop over the particles (computeAcceleration), which
    // fills each particle's factors there: one loop over the particles fewer per step.
    void prepare(const Particles& pa, const TaitEos& eos, bool needSoundSpeed) {
        volume.resize(pa.size()), pOverRho2.resize(pa.size());
        if (needSoundSpeed) soundSpeed.resize(pa.size());
        pending = &eos, pendingSoundSpeed = needSoundSpeed;
    }
    const TaitEos* pending = nullptr; // prepared, not yet filled
    bool pendingSoundSpeed = false;
    void fill(const Particles& pa, int a) {
        const std::size_t i = std::size_t(a);
        const double invRho = 1 / pa.rho[i];
        volume[i] = S(pa.m[i] * invRho);
        pOverRho2[i] = S(pa.p[i] * invRho * invRho);
        if (pendingSoundSpeed) soundSpeed[i] = S(pending->soundSpeed(pa.rho[i]));
    }
};
using ParticleFactors = ParticleFactorsOf<double>;

// Per-particle inputs of the density pass: the diffusion's weight m/rho (0 for walls: the
// diffusion acts between fluid particles only), and rho / c^2 (the hydrostatic density
// gradient is -g rho / c^2).
// S: the passes' precision (in single, also the pass's copies and sums: ParticleFactorsOf).
template <class S> struct DensityRateFactorsOf {
    std::vector<S> diffusionWeight, rhoOverC2;
    std::vector<S> gradRhoX, gradRhoZ;  // renormalised density gradient (delta-SPH only)
    std::vector<S> vx, vz, rho, m, sum; // (single precision only)
    // rho / c^2 only with 'hydrostatic' (the Molteni-Colagrossi form's: a power per particle).
    // (each thread over its particleRange of 'cells')
    void update(const Particles& pa, const TaitEos& eos, bool hydrostatic = true,
                const CellStencil* cells = nullptr) {
        prepare(pa, eos, hydrostatic);
        forEachParticle(cells, int(pa.size()), [&](int a) { fill(pa, a); });
        pending = nullptr;
    }
    // The same left to computeDensityRate's first loop over the particles (as
    // ParticleFactorsOf::prepare).
    void prepare(const Particles& pa, const TaitEos& eos, bool hydrostatic = true) {
        diffusionWeight.resize(pa.size());
        if (hydrostatic) rhoOverC2.resize(pa.size());
        pending = &eos, pendingHydrostatic = hydrostatic;
    }
    const TaitEos* pending = nullptr; // prepared, not yet filled
    bool pendingHydrostatic = false;
    void fill(const Particles& pa, int a) {
        const std::size_t i = std::size_t(a);
        diffusionWeight[i] = S(pa.type[i] == 0 ? pa.m[i] / pa.rho[i] : 0.0);
        if (!pendingHydrostatic) return;
        const double c = pending->soundSpeed(pa.rho[i]);
        rhoOverC2[i] = S(pa.rho[i] / (c * c));
    }
};
using DensityRateFactors = DensityRateFactorsOf<double>;

} // namespace nami
