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
        forEachParticle(cells, int(pa.size()), filler(pa));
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
    // Fills particle a's factors (after prepare()); plain pointers and values, for the
    // loops to capture by value.
    struct Filler {
        const double *m, *rho, *p;
        S *volume, *pOverRho2, *soundSpeed;
        TaitEos eos;
        bool withSoundSpeed;
        void operator()(int a) const { (*this)(a, a + 1); }
        // The same for the particles [begin, end), in loops the compiler vectorises (as
        // DensityRateFactorsOf::Filler's).
        void operator()(int begin, int end) const {
            fillVolumes(begin, end, m, rho, p, volume, pOverRho2);
            if (!withSoundSpeed) return;
            for (int a = begin; a < end; ++a)
                soundSpeed[a] = S(eos.soundSpeed(rho[a]));
        }
        static void fillVolumes(int begin, int end, const double* __restrict m,
                                const double* __restrict rho, const double* __restrict p,
                                S* __restrict volume, S* __restrict pOverRho2) {
            for (int a = begin; a < end; ++a) {
                const double invRho = 1 / rho[a];
                volume[a] = S(m[a] * invRho);
                pOverRho2[a] = S(p[a] * invRho * invRho);
            }
        }
    };
    Filler filler(const Particles& pa) {
        return {pa.m.data(),
                pa.rho.data(),
                pa.p.data(),
                volume.data(),
                pOverRho2.data(),
                soundSpeed.data(),
                pending ? *pending : TaitEos{},
                pendingSoundSpeed};
    }
};
using ParticleFactors = ParticleFactorsOf<double>;

// A pass's first loop over the particles [begin, end) (a thread's: forEachInBands' before):
// the factors (a Filler's, where 'fillFactors') and then body(a) for each of them.
// FillAhead: the factors filled over the whole range first, in the Filler's vectorised
// loops (double precision), else per particle before body(a) (single precision, whose
// body fills the state's copies from the same particle's values).
template <bool FillAhead, class Fill, class Body>
void fillFactorsThen(int begin, int end, bool fillFactors, const Fill& fill, const Body& body) {
    if (FillAhead && fillFactors) fill(begin, end);
    Body local(body); // (copied into the thread's frame, as forEachParticle does)
    for (int a = begin; a < end; ++a) {
        if (!FillAhead && fillFactors) fill(a); // (a's own factors: no other's read)
        local(a);
    }
}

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
        forEachParticle(cells, int(pa.size()), filler(pa));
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
    // Fills particle a's factors (after prepare()), as ParticleFactorsOf::Filler.
    struct Filler {
        const int* type;
        const double *m, *rho;
        S *diffusionWeight, *rhoOverC2;
        TaitEos eos;
        bool hydrostatic;
        void operator()(int a) const { (*this)(a, a + 1); }
        // The same for the particles [begin, end), in loops the compiler vectorises (per
        // particle, the branches on the settings and the power's kept them scalar).
        void operator()(int begin, int end) const {
            fillWeights(begin, end, type, m, rho, diffusionWeight);
            if (!hydrostatic) return;
            if (eos.wholeGamma == 7)
                fillRhoOverC2Gamma7(begin, end, rho, eos.rho0, eos.c0, rhoOverC2);
            else
                for (int a = begin; a < end; ++a) {
                    const double c = eos.soundSpeed(rho[a]);
                    rhoOverC2[a] = S(rho[a] / (c * c));
                }
        }
        static void fillWeights(int begin, int end, const int* __restrict type,
                                const double* __restrict m, const double* __restrict rho,
                                S* __restrict weight) {
            for (int a = begin; a < end; ++a)
                weight[a] = S(type[a] == 0 ? m[a] / rho[a] : 0.0);
        }
        // (c = c0 x^3, TaitEos::soundSpeed for gamma 7, with the power's exponent a constant)
        static void fillRhoOverC2Gamma7(int begin, int end, const double* __restrict rho,
                                        double rho0, double c0, S* __restrict rhoOverC2) {
            for (int a = begin; a < end; ++a) {
                const double c = c0 * TaitEos::wholePower(rho[a] / rho0, 3);
                rhoOverC2[a] = S(rho[a] / (c * c));
            }
        }
    };
    Filler filler(const Particles& pa) {
        return {pa.type.data(),         pa.m.data(),      pa.rho.data(),
                diffusionWeight.data(), rhoOverC2.data(), pending ? *pending : TaitEos{},
                pendingHydrostatic};
    }
};
using DensityRateFactors = DensityRateFactorsOf<double>;

} // namespace nami
