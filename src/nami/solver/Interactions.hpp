#pragma once
// The interaction passes over each particle's cell stencil (CellStencil: at most five runs
// of consecutive particles), templated on the kernel, the momentum form and the optional
// terms, so that the inner loops have no virtual call, look-up or branch on settings per
// pair. The loops take eight consecutive candidates at a time (Lanes: contiguous loads,
// one vector instruction for eight pairs), each lane summing its own share, the lanes
// added in a fixed order at the end: the sums differ from a sequential loop's in round-off
// only, and do not depend on the thread count. A candidate beyond the kernel's support
// adds exactly 0 (W and its gradient vanish there), and so does the particle itself (its
// r_ab = 0, v_ab = 0, rho_b - rho_a = 0); terms between fluid particles only carry the
// stencil's fluid weight (1 or 0) instead of a branch.
#include "nami/core/Vec2.hpp"
#include "nami/kernels/Kernels.hpp"
#include "nami/neighbours/CellStencil.hpp"
#include "nami/particles/Particles.hpp"
#include "nami/physics/PairTerms.hpp"
#include "nami/physics/TaitEos.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace nami {

struct InteractionParams {
    TaitEos eos;
    Vec2 g{0, -9.81};
    double alpha = 0, beta = 0;
    double diffusion = 0; // delta h c0, 0 = off
    double contactRadius = 0, contactStrength = 0; // wall contact r0 [m], c0^2/r0; 0 = off
};

// Fluid pressures from the equation of state.
inline void updateFluidPressure(Particles& pa, const TaitEos& eos) {
    const int n = int(pa.size());
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
        if (pa.type[i] == 0) pa.p[i] = eos.pressure(pa.rho[i]);
}

// Wall (dummy) particle pressure extrapolated from the fluid (Adami, Hu & Adams 2012):
//   p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf) / sum_f W_wf,
// clamped at 0 so walls never pull fluid; the density follows from the equation of state.
// a_w: the paddle's acceleration (horizontal) for its particles, 0 for the fixed walls.
// 'scratch' holds the new pressures until all are known: the loops read the walls' p and
// rho too (weighted 0), so none is written while they run.
template <class K>
void updateWallPressure(Particles& pa, const CellStencil& cells, const K& kernel,
                        const InteractionParams& prm, double paddleAcceleration,
                        std::vector<double>& scratch) {
    const int n = int(pa.size());
    scratch.resize(pa.size());
    double* __restrict newP = scratch.data();
    const double* __restrict x = pa.x.data(), * __restrict z = pa.z.data();
    const double* __restrict p = pa.p.data(), * __restrict rho = pa.rho.data();
    const int* __restrict type = pa.type.data();
    const double* __restrict fluid = cells.fluidWeight();
#pragma omp parallel for schedule(guided, 16)
    for (int w = 0; w < n; ++w) {
        if (type[w] == 0) continue;
        if (!cells.fluidAmong(std::size_t(w))) { // dry: as with no fluid within the kernel
            newP[w] = 0;
            continue;
        }
        const double xw = x[w], zw = z[w];
        Lanes sumW{}, sumP{}, sumRx{}, sumRz{};
        forEachCandidateBlock(cells.runs(std::size_t(w)), n, [&](int b0, auto weight) {
            using T = decltype(weight);
            const T dx = xw - loadLanes<T>(x + b0), dz = zw - loadLanes<T>(z + b0);
            const T rhoF = loadLanes<T>(rho + b0);
            const T W = kernel.W(sqrtLanes(dx * dx + dz * dz)) * weight *
                        loadLanes<T>(fluid + b0); // fluid neighbours only
            accumulate(sumW, W);
            accumulate(sumP, loadLanes<T>(p + b0) * W);
            accumulate(sumRx, rhoF * dx * W);
            accumulate(sumRz, rhoF * dz * W);
        });
        const double sW = sumLanes(sumW);
        double pw = 0;
        if (sW > 0) {
            const double aw = type[w] == int(ParticleType::Paddle) ? paddleAcceleration : 0.0;
            const double gx = prm.g.x - aw, gz = prm.g.z;
            pw = std::max(0.0, (sumLanes(sumP) + gx * sumLanes(sumRx) + gz * sumLanes(sumRz)) / sW);
        }
        newP[w] = pw;
    }
#pragma omp parallel for schedule(static)
    for (int w = 0; w < n; ++w)
        if (type[w] != 0) pa.p[w] = newP[w], pa.rho[w] = prm.eos.density(newP[w]);
}

// Per-particle inputs of the pair loops, computed once per pass (O(N), not O(pairs)):
// volume m / rho, p / rho^2, c.
struct ParticleFactors {
    std::vector<double> volume, pOverRho2, soundSpeed;
    void update(const Particles& pa, const TaitEos& eos, bool needSoundSpeed) {
        const int n = int(pa.size());
        volume.resize(pa.size()), pOverRho2.resize(pa.size());
        if (needSoundSpeed) soundSpeed.resize(pa.size());
#pragma omp parallel for schedule(static)
        for (int i = 0; i < n; ++i) {
            const double invRho = 1 / pa.rho[i];
            volume[i] = pa.m[i] * invRho;
            pOverRho2[i] = pa.p[i] * invRho * invRho;
            if (needSoundSpeed) soundSpeed[i] = eos.soundSpeed(pa.rho[i]);
        }
    }
};

// The wall-contact push (cx, cz) of fluid particle a, kept along the wall's outward normal
// only, only if it points outward (the dashpot may brake a particle leaving the wall,
// never pull it back), and only while the particle is not moving away from the wall
// (relative velocity (ux, uz) . n <= 0): n = -grad sum_w W(r_aw), the gradient of the wall
// particles' kernel sum, smooth along a wall (the kernel spans four of its particles).
// The pairs' radial pushes alone would leave wells between neighbouring wall particles
// (0.2 dx deep) that hold a thin film on a gentle slope; without their tangential part a
// film slides as on the smooth frictionless wall the boundary stands for. Released as the
// particle leaves, the push only ever takes energy out: where the normal turns, at a
// convex corner, a particle sliding past would otherwise be pushed along its own motion
// on the way out (the flare's overhang at dx 0.01: a film at 3.5 m/s shot off the tip at
// 6.7 m/s and went to 0.70 rho0, stopping the run).
template <class K>
inline void projectOnWallNormal(int a, const double* x, const double* z, const int* type,
                                const CellStencil& cells, const K& kernel, double ux, double uz,
                                double& cx, double& cz) {
    double nx = 0, nz = 0;
    const CellStencil::Runs& runs = cells.runs(std::size_t(a));
    for (int r = 0; r < runs.count; ++r)
        for (int b = runs.first[r]; b < runs.last[r]; ++b) {
            if (type[b] == 0) continue;
            const double dx = x[a] - x[b], dz = z[a] - z[b];
            const double F = kernel.gradFactor(std::sqrt(dx * dx + dz * dz)); // <= 0
            nx -= F * dx, nz -= F * dz;
        }
    const double n2 = nx * nx + nz * nz;
    const double along = n2 > 0 ? (cx * nx + cz * nz) / n2 : 0.0;
    const bool push = along > 0 && ux * nx + uz * nz <= 0;
    cx = push ? along * nx : 0.0;
    cz = push ? along * nz : 0.0;
}

// The renormalised density gradient of a fluid particle over its fluid neighbours
// (Antuono et al. 2010, the delta-SPH's):
//   <grad rho>_a = L_a sum_b (rho_b - rho_a) grad_a W_ab V_b,
//   L_a = [sum_b (r_b - r_a) (x) grad_a W_ab V_b]^-1,
// exact for any linear field whatever the neighbours' arrangement (a free surface, a wall,
// where the fluid stencil is one-sided), so the diffusion built on it leaves the
// hydrostatic field alone with no correction. Where the matrix is singular or nearly so
// (a particle with fewer than a line of neighbours: splash), the gradient is taken as 0.
// Summed in the momentum pass (computeAcceleration), which visits the same pairs.
struct DensityGradientSums {
    // B = -sum F V r_ab r_ab^T (symmetric, positive: F <= 0), s = sum (rho_b - rho_a) F V r_ab,
    // with r_ab = (dx, dz), F V = F V_b (0 for a wall particle); summed in the pass's loop.
    double bxx = 0, bxz = 0, bzz = 0, sx = 0, sz = 0;
    void solve(double& gx, double& gz) const {
        // A full support gives B = I; 0.01 of that is a particle with no neighbours across
        // one direction.
        const double det = bxx * bzz - bxz * bxz;
        if (det < 0.01) {
            gx = gz = 0;
            return;
        }
        gx = (bzz * sx - bxz * sz) / det;
        gz = (bxx * sz - bxz * sx) / det;
    }
};

// Whether some fluid particle other than a lies within sqrt(radius2) of it. In the water
// that is one of the particles next to it in memory (its own cell's), looked at first.
inline bool hasFluidNeighbour(int a, const CellStencil::Runs& runs, int n, const double* x,
                              const double* z, const double* fluid, double radius2) {
    auto near = [&](int b) {
        const double dx = x[a] - x[b], dz = z[a] - z[b];
        return b != a && fluid[b] > 0 && dx * dx + dz * dz < radius2;
    };
    for (int k = 1; k <= 8; ++k)
        if ((a + k < n && near(a + k)) || (a - k >= 0 && near(a - k))) return true;
    for (int r = 0; r < runs.count; ++r)
        for (int b = runs.first[r]; b < runs.last[r]; ++b)
            if (near(b)) return true;
    return false;
}

// Acceleration of fluid particles (momentum equation + gravity, + wall contact); returns
// max |a|. 'contacts' counts the fluid particles that felt the wall-contact term.
// (releaseVx, releaseVz): the velocities that decide the contact's release, the current
// ones unless given. A two-stage integrator passes its start-of-step velocities at the
// second stage: judged on the predicted velocity, a push strong enough to turn the
// particle within the half step released itself there, so the step that counts never
// carried it (the predictor-corrector's wave flume at dx 0.04: bed particles at the
// paddle's foot slipped under the bed's first layer and reached 1.9 m/s by 8 s, against
// 0.3 m/s in the flow; with the symplectic integrator it stayed at 0.3; test:
// HardCases.StandardSchemeAtThePaddleKeepsToTheWaves).
// With (gradRhoX, gradRhoZ) given, the same loop also sums each fluid particle's
// renormalised density gradient (DensityGradientSums above) for the delta-SPH diffusion of the
// density pass that follows at the same positions and densities: no pass of its own.
template <class K, MomentumForm M, bool Viscous, bool Gradient = false>
double computeAcceleration(const Particles& pa, const CellStencil& cells, const K& kernel,
                           const InteractionParams& prm, const ParticleFactors& f,
                           std::vector<double>& ax, std::vector<double>& az, long& contacts,
                           const std::vector<double>* releaseVx = nullptr,
                           const std::vector<double>* releaseVz = nullptr,
                           std::vector<double>* gradRhoX = nullptr,
                           std::vector<double>* gradRhoZ = nullptr) {
    const int n = int(pa.size());
    const double *__restrict x = pa.x.data(), *__restrict z = pa.z.data();
    const double *__restrict vx = pa.vx.data(), *__restrict vz = pa.vz.data();
    const double* uRelease = releaseVx ? releaseVx->data() : vx;
    const double* wRelease = releaseVz ? releaseVz->data() : vz;
    const double *__restrict p = pa.p.data(), *__restrict m = pa.m.data();
    const double* __restrict rho = pa.rho.data(), * __restrict volume = f.volume.data();
    const double* __restrict pOverRho2 = f.pOverRho2.data();
    const double* __restrict c = f.soundSpeed.data();
    const int* __restrict type = pa.type.data();
    const double* __restrict fluid = cells.fluidWeight();
    double* gx = Gradient ? gradRhoX->data() : nullptr;
    double* gz = Gradient ? gradRhoZ->data() : nullptr;
    const double h = kernel.h, alpha = prm.alpha, beta = prm.beta;
    const double r0 = prm.contactRadius, r02 = r0 * r0, strength = prm.contactStrength;
    const double dampingRate = r0 > 0 ? 2 * std::sqrt(2 * strength / r0) : 0; // 2 sqrt2 c0/r0
    const double radius2 = kernel.radius() * kernel.radius();
    const double scale = kernel.gradShapeScale();
    constexpr double farAway = 1e300; // [m^2]
    double maxA2 = 0;
    long touched = 0;
#pragma omp parallel for schedule(guided, 16) reduction(max : maxA2) reduction(+ : touched)
    for (int a = 0; a < n; ++a) {
        if (type[a] != 0) {
            ax[a] = az[a] = 0;
            if constexpr (Gradient) gx[a] = gz[a] = 0; // read (with weight 0) by the density pass
            continue;
        }
        const double xa = x[a], za = z[a], vxa = vx[a], vza = vz[a], pA = p[a], rhoA = rho[a];
        const double pOverRho2A = pOverRho2[a];
        const double cA = Viscous ? c[a] : 0;
        constexpr bool ec = M == MomentumForm::EnergyConserving;
        // (sums of the kernel gradient's shape: scaled once at the end)
        Lanes sx{}, sz{}, bxx{}, bxz{}, bzz{}, gsx{}, gsz{};
        Lanes nearestWall = splat<Lanes>(farAway); // the smallest r^2 to a wall particle
        const CellStencil::Runs& runs = cells.runs(std::size_t(a));
        // A particle with no fluid particle within its kernel is a drop in the air, at the
        // air's pressure: the tension its density may still carry (a drop keeps the
        // density it left the water with: computeDensityRate) has nothing to pull on.
        // Left in, it held such a drop to a wall: one at 0.83 rho0 (-53 kPa) slid along
        // the vertical seawall's crest at dx 0.04, within its first layer, and was drawn
        // 1.2 dx into the wall at its edge.
        const bool drop = pA < 0 && !hasFluidNeighbour(a, runs, n, x, z, fluid, radius2);
        const double pOwn = drop ? 0.0 : pA, pOverRho2Own = drop ? 0.0 : pOverRho2A;
        forEachCandidateBlock(runs, n, [&](int b0, auto weight) {
            using T = decltype(weight);
            const T dx = xa - loadLanes<T>(x + b0), dz = za - loadLanes<T>(z + b0);
            const T r2 = dx * dx + dz * dz;
            const T F = kernel.gradShape(sqrtLanes(r2)) * weight;
            const T fluidB = loadLanes<T>(fluid + b0);
            const T volumeB = loadLanes<T>(volume + b0); // m_b / rho_b
            // m_b P_ab, P_ab the pressure term: (p_a + p_b) / (rho_a rho_b) in the paper's
            // form (its 1 / rho_a applied to the sums at the end), p_a / rho_a^2 +
            // p_b / rho_b^2 in Monaghan's (1992); + Pi_ab, the artificial viscosity.
            T mP;
            if constexpr (ec)
                mP = (pOwn + loadLanes<T>(p + b0)) * volumeB;
            else
                mP = (pOverRho2Own + loadLanes<T>(pOverRho2 + b0)) * loadLanes<T>(m + b0);
            if constexpr (Viscous) { // fluid pairs only
                const T vDotR =
                    (vxa - loadLanes<T>(vx + b0)) * dx + (vza - loadLanes<T>(vz + b0)) * dz;
                const T Pi =
                    artificialViscosity(vDotR, r2, h, 0.5 * (cA + loadLanes<T>(c + b0)),
                                        0.5 * (rhoA + loadLanes<T>(rho + b0)), alpha, beta);
                mP += fluidB * Pi * ((ec ? rhoA : 1.0) * loadLanes<T>(m + b0));
            }
            const T s = mP * F;
            accumulate(sx, s * dx);
            accumulate(sz, s * dz);
            if constexpr (Gradient) { // fluid neighbours only
                const T FV = F * fluidB * volumeB;
                const T dRho = loadLanes<T>(rho + b0) - rhoA;
                accumulate(bxx, -FV * dx * dx), accumulate(bxz, -FV * dx * dz);
                accumulate(bzz, -FV * dz * dz);
                accumulate(gsx, dRho * FV * dx), accumulate(gsz, dRho * FV * dz);
            }
            // (a fluid candidate, or one weighted 0, as far away)
            keepSmallest(nearestWall, select(weight > 0, r2 + fluidB * farAway, splat<T>(farAway)));
        });
        if constexpr (Gradient) {
            DensityGradientSums grad;
            grad.bxx = scale * sumLanes(bxx), grad.bxz = scale * sumLanes(bxz);
            grad.bzz = scale * sumLanes(bzz);
            grad.sx = scale * sumLanes(gsx), grad.sz = scale * sumLanes(gsz);
            grad.solve(gx[a], gz[a]);
        }
        double cx = 0, cz = 0;
        if (smallestLane(nearestWall) < r02) { // rare: only where a wall would leak
            double wallVx = 0, wallVz = 0; // summed velocities of the wall particles in contact
            int inContact = 0;
            for (int r = 0; r < runs.count; ++r)
                for (int b = runs.first[r]; b < runs.last[r]; ++b) {
                    const double dx = xa - x[b], dz = za - z[b];
                    const double r2 = dx * dx + dz * dz;
                    if (!(r2 < r02 && type[b] != 0)) continue;
                    const double vDotR = (vxa - vx[b]) * dx + (vza - vz[b]) * dz;
                    const double s = wallContactFactor(r2, r0, strength) -
                                     wallContactDamping(r2, r0, dampingRate) * vDotR / r2;
                    cx += s * dx;
                    cz += s * dz;
                    wallVx += uRelease[b], wallVz += wRelease[b], ++inContact;
                }
            if (cx != 0 || cz != 0) { // rare: a few particles a step
                ++touched;
                projectOnWallNormal(a, x, z, type, cells, kernel, uRelease[a] - wallVx / inContact,
                                    wRelease[a] - wallVz / inContact, cx, cz);
            }
        }
        const double sumScale = ec ? scale / rhoA : scale;
        ax[a] = -sumScale * sumLanes(sx) + cx + prm.g.x;
        az[a] = -sumScale * sumLanes(sz) + cz + prm.g.z;
        maxA2 = std::max(maxA2, ax[a] * ax[a] + az[a] * az[a]);
    }
    contacts += touched;
    return std::sqrt(maxA2);
}

// Per-particle inputs of the density pass: the diffusion's weight m/rho (0 for walls: the
// diffusion acts between fluid particles only), and rho / c^2 (the hydrostatic density
// gradient is -g rho / c^2).
struct DensityRateFactors {
    std::vector<double> diffusionWeight, rhoOverC2;
    std::vector<double> gradRhoX, gradRhoZ; // renormalised density gradient (delta-SPH only)
    // rho / c^2 only with 'hydrostatic' (the Molteni-Colagrossi form's: a power per particle).
    void update(const Particles& pa, const TaitEos& eos, bool hydrostatic = true) {
        const int n = int(pa.size());
        diffusionWeight.resize(pa.size());
        if (hydrostatic) rhoOverC2.resize(pa.size());
#pragma omp parallel for schedule(static)
        for (int i = 0; i < n; ++i) {
            diffusionWeight[i] = pa.type[i] == 0 ? pa.m[i] / pa.rho[i] : 0.0;
            if (!hydrostatic) continue;
            const double c = eos.soundSpeed(pa.rho[i]);
            rhoOverC2[i] = pa.rho[i] / (c * c);
        }
    }
};

// Density rate of fluid particles, with the velocities currently in 'pa':
//   D_a = sum_b m_b (v_a - v_b) . grad_a W_ab  (+ density diffusion, fluid pairs);
// 0 for a particle with no fluid neighbour (a drop in the air).
// The hydrostatic density difference removed from the diffusion is the local one,
//   rho^H_b - rho^H_a = g (z_a - z_b) (rho/c^2)_mean,
// exact to first order at any depth and antisymmetric in a, b (mass is conserved).
// Each diffusion term is a separate instantiation, so the pure scheme's loop carries none
// of it.
enum class DiffusionTerm { None, MolteniColagrossi, DeltaSPH };
template <class K, DiffusionTerm Diffusion>
void computeDensityRate(const Particles& pa, const CellStencil& cells, const K& kernel,
                        const InteractionParams& prm, const DensityRateFactors& f,
                        std::vector<double>& D) {
    const int n = int(pa.size());
    const double *__restrict x = pa.x.data(), *__restrict z = pa.z.data();
    const double *__restrict vx = pa.vx.data(), *__restrict vz = pa.vz.data();
    const double *__restrict m = pa.m.data(), *__restrict rho = pa.rho.data();
    const double* __restrict diffusionWeight = f.diffusionWeight.data();
    const double* __restrict rhoOverC2 = f.rhoOverC2.data();
    const double* __restrict gx = f.gradRhoX.data();
    const double* __restrict gz = f.gradRhoZ.data();
    const double* __restrict fluid = cells.fluidWeight();
    const int* __restrict type = pa.type.data();
    const double h = kernel.h;
    const double halfG = -0.5 * prm.g.z;
    const double twoCoefficient = 2 * prm.diffusion; // 2 delta h c0
    const double coefficient = prm.diffusion;
    const double eps2 = 0.01 * h * h;
    const double radius2 = kernel.radius() * kernel.radius();
#pragma omp parallel for schedule(guided, 16)
    for (int a = 0; a < n; ++a) {
        if (type[a] != 0) {
            D[a] = 0;
            continue;
        }
        const double xa = x[a], za = z[a], vxa = vx[a], vza = vz[a], rhoA = rho[a];
        const double rhoOverC2A = Diffusion == DiffusionTerm::MolteniColagrossi ? rhoOverC2[a] : 0;
        const double gxA = Diffusion == DiffusionTerm::DeltaSPH ? gx[a] : 0;
        const double gzA = Diffusion == DiffusionTerm::DeltaSPH ? gz[a] : 0;
        // (the sum of the kernel gradient's shape, scaled at the end; the fluid particles
        // within the kernel, a itself among them)
        Lanes sum{}, fluidWithin{};
        forEachCandidateBlock(cells.runs(std::size_t(a)), n, [&](int b0, auto weight) {
            using T = decltype(weight);
            const T dx = xa - loadLanes<T>(x + b0), dz = za - loadLanes<T>(z + b0);
            const T r2 = dx * dx + dz * dz;
            const T F = kernel.gradShape(sqrtLanes(r2)) * weight;
            accumulate(fluidWithin,
                       select(r2 < radius2, loadLanes<T>(fluid + b0) * weight, splat<T>(0)));
            T term = loadLanes<T>(m + b0) *
                     ((vxa - loadLanes<T>(vx + b0)) * dx + (vza - loadLanes<T>(vz + b0)) * dz);
            if constexpr (Diffusion == DiffusionTerm::MolteniColagrossi) {
                // Molteni & Colagrossi (2009) with the hydrostatic part removed (Fourtakas
                // et al. 2019), so a stratified column at rest is left alone:
                //   2 delta h c0 (rho_b - rho_a - rhoHydroBA) r^2/(r^2 + 0.01 h^2) (-F) m_b/rho_b
                // (the wall's weight 0 leaves walls out without a branch).
                const T rhoHydroBA = halfG * dz * (rhoOverC2A + loadLanes<T>(rhoOverC2 + b0));
                term -= twoCoefficient * (loadLanes<T>(rho + b0) - rhoA - rhoHydroBA) * r2 /
                        (r2 + eps2) * loadLanes<T>(diffusionWeight + b0);
            } else if constexpr (Diffusion == DiffusionTerm::DeltaSPH) {
                // Antuono et al. (2010): the difference less its linear part, from both
                // particles' renormalised gradients, so only what no linear field explains
                // (particle-scale noise) is diffused:
                //   delta h c0 psi_ba r^2/(r^2 + 0.01 h^2) (-F) m_b/rho_b,
                //   psi_ba = 2 (rho_b - rho_a) + (grad rho_a + grad rho_b) . r_ab.
                const T psi = 2 * (loadLanes<T>(rho + b0) - rhoA) +
                              (gxA + loadLanes<T>(gx + b0)) * dx +
                              (gzA + loadLanes<T>(gz + b0)) * dz;
                term -= coefficient * psi * r2 / (r2 + eps2) * loadLanes<T>(diffusionWeight + b0);
            }
            accumulate(sum, term * F);
        });
        // A particle with no fluid particle within its kernel is a drop in the air: the
        // sum, over wall particles alone, says nothing of its volume (a drop hopping down
        // a dry slope drove it below 0.7 rho0), so it keeps the density it left with.
        D[a] = sumLanes(fluidWithin) > 1 ? kernel.gradShapeScale() * sumLanes(sum) : 0.0;
    }
}

} // namespace nami
